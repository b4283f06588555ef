// Slow phantom checks (ctest label "slow"; run with PNEUMA_TEST_ALL=1 scripts/run-tests.sh).
#include <gtest/gtest.h>

#include <iostream>

#include "anatomy/phantom/phantom_checks.h"
#include "anatomy/totalsegmentator_ids.h"
#include "core/parallel.h"
#include "phantom_fixture.h"

using namespace pneuma;
using namespace pneuma::phantom;
using namespace pneuma::phantom::testing;

// The exact volume change equals a 2x2x2 sub-sampled rendering of
// the moved lungs within 2 %.
TEST(PhantomSlow, JacobianVolumeChangeMatchesSubsampledRendering) {
  const auto& s = shared();
  const Inspiration& in = inspiration();
  auto subsampled = [&](const BreathingMotion* m) {
    std::vector<double> vol(static_cast<std::size_t>(s.grid.size[2]), 0);
    parallel_for(s.grid.size[2], [&](int k) {
      for (int j = 0; j < s.grid.size[1]; ++j)
        for (int i = 0; i < s.grid.size[0]; ++i)
          for (int c = 0; c < 8; ++c) {
            const Eigen::Vector3d off(((c & 1) + 0.5) / 2 - 0.5, (((c >> 1) & 1) + 0.5) / 2 - 0.5, (((c >> 2) & 1) + 0.5) / 2 - 0.5);
            const Eigen::Vector3d x = s.grid.point(i, j, k) + off.cwiseProduct(s.grid.spacing);
            if (ts::is_lung(s.model.label_at(m ? m->inverse(x) : x))) vol[static_cast<std::size_t>(k)] += s.grid.voxel_volume() / 8000;
          }
    });
    double v = 0;
    for (double q : vol) v += q;
    return v;
  };
  const double exact = lung_volume_change_ml(in.field, s.labels);
  const double rendered = subsampled(&in.motion) - subsampled(nullptr);
  std::cout << "tidal volume: Jacobian " << exact << " mL, 2x2x2 rendering " << rendered << " mL\n";
  EXPECT_NEAR(rendered, exact, 0.02 * exact);
}
