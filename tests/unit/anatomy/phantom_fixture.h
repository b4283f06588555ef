#pragma once
// The default phantom and its end-inspiration state, built once per test program.
#include "anatomy/phantom/breathing_motion.h"
#include "anatomy/phantom/phantom_render.h"
#include "anatomy/phantom/thorax_model.h"

namespace pneuma::phantom::testing {

// One default phantom shared by the tests (3 mm, the sample spacing).
struct Shared {
  PhantomParams params;
  ThoraxModel model{params};
  Grid grid = phantom_grid(model, params.spacing);
  LabelVolume labels = render_labels(model, grid, nullptr);
};
inline const Shared& shared() {
  static const Shared s;
  return s;
}

struct Inspiration {
  BreathingMotion motion{shared().model, shared().grid};
  DisplacementField field;
  LabelVolume labels;
  Inspiration() {
    motion.set_amplitude(1.0);
    field = render_field(motion, shared().grid);
    labels = render_labels(shared().model, shared().grid, &motion);
  }
};
inline const Inspiration& inspiration() {
  static const Inspiration s;
  return s;
}


}  // namespace pneuma::phantom::testing
