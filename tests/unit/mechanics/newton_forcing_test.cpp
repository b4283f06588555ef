// The forcing term of Pneuma's inexact Newton method (newton.h: Eisenstat & Walker's choice 2
// with Kelley's safeguard), rule by rule.
#include <gtest/gtest.h>

#include "mechanics/solver/newton.h"

using namespace pneuma::mechanics;

namespace {
NewtonSettings forcing(double max, double gamma = 0.9) {
  NewtonSettings s;
  s.forcing_max = max;
  s.forcing_gamma = gamma;
  return s;
}
}  // namespace

TEST(NewtonForcing, TheFirstIterationSolvesToTheLoosestTerm) {
  EXPECT_DOUBLE_EQ(forcing_term(forcing(0.1), 1, 100, 0, 0, 0, 1e-4, 0), 0.1);
}

TEST(NewtonForcing, LaterTermsFollowTheSquareOfTheResidualsRatio) {
  // |R| fell from 100 to 10: eta = 0.9 * 0.1^2 = 9e-3
  EXPECT_NEAR(forcing_term(forcing(0.1), 2, 10, 0, 100, 0.1, 1e-6, 0), 9e-3, 1e-15);
  // ... and never above forcing_max, even when the residual grew
  EXPECT_DOUBLE_EQ(forcing_term(forcing(0.1), 2, 300, 0, 100, 0.1, 1e-6, 0), 0.1);
}

TEST(NewtonForcing, ASuddenDropIsNotTrustedAtOnce) {
  // with a loose last term (0.5: gamma eta^2 = 0.225 > 0.1) a thousandfold drop of the ratio
  // still solves only to 0.225
  EXPECT_NEAR(forcing_term(forcing(0.5), 3, 1e-1, 0, 1e2, 0.5, 1e-9, 0), 0.225, 1e-12);
  // once the last term was tight (gamma eta^2 <= 0.1), the ratio rules
  EXPECT_NEAR(forcing_term(forcing(0.5), 3, 1e-1, 0, 1e2, 0.3, 1e-9, 0), 0.9e-6, 1e-18);
}

TEST(NewtonForcing, TheLastIterationIsNotOverSolved) {
  // |R_u| = 1e-3 with a target of 1e-4: half the way, 0.05, is enough, whatever the ratio says
  EXPECT_NEAR(forcing_term(forcing(0.1), 4, 1e-3, 0, 1, 1e-3, 1e-4, 0), 0.05, 1e-15);
  // the pressure residual still to go counts too: |R_p| = 1 against 1e-3 holds it at 5e-4
  EXPECT_NEAR(forcing_term(forcing(0.1), 4, 1e-3, 1, 1, 1e-3, 1e-4, 1e-3), 5e-4, 1e-15);
}
