#pragma once
// Force-length relations of the Hill-type muscle (thesis §2.1.2), dimensionless, as functions
// of the fibre stretch lambda:
//   passive parallel element, eq. 2.6-2.7 (see PassiveFibreParams for the units of A);
//   active contractile element, eq. 2.9 (intercostal) and 2.10 (diaphragm): piecewise linear on
//   0.6 <= lambda < 1.2 (baboon data), 0 outside (but for the end ramps below).
// Each comes with its derivative and its integral from 1 to lambda (the strain energies of
// eq. 2.14-2.15 divided by T0).
#include <array>

namespace pneuma::mechanics {

// The passive fibre as a nominal stress, T_PE = T0 f_PE = 2 a A (lambda - 1) exp(a (lambda - 1)^2)
// for lambda > 1 (eq. 2.6-2.7), with A a stress: Martins et al. 1998 give A = 0.584 kPa
// (REFERENCES.md), and public implementations of their model use A as the fibre energy's
// stress scale, W_PE = A [exp(a (lambda - 1)^2) - 1]. Read as a dimensionless ratio multiplied by
// T0 = 0.3 MPa instead, the passive fibre would carry 1.6 T0 at 10 % stretch, where measured
// passive muscle tension is a few per cent of T0; with A in kPa it carries 0.5 % at 10 % and
// 54 % at 50 %.
struct PassiveFibreParams {
  double a = 12.43;     // dimensionless (Martins et al. 1998)
  double A = 0.584e-3;  // MPa (0.584 kPa)
};

double passive_stress(const PassiveFibreParams& p, double lambda);           // T_PE, MPa
double passive_stress_slope(const PassiveFibreParams& p, double lambda);     // d T_PE / d lambda, MPa
double passive_stress_integral(const PassiveFibreParams& p, double lambda);  // int_1^lambda T_PE (eq. 2.14), MPa

enum class ForceLengthTable { Intercostal, Diaphragm };

// Newton's method needs a continuous tangent: at each interior breakpoint (0.7 ... 1.1) the
// two lines are joined by the parabola over [k - h, k + h] that matches both lines' values and
// slopes there (h = smoothing / 2). The activated fibres of a nearly isometric contraction sit at
// the optimum 1.0, where the slope jumps from +3.10 to -2.30 (eq. 2.9): unsmoothed, Newton
// stalls there at 1e-4 of its first residual on the thorax. With the default 0.01 the curve
// moves by at most |s2 - s1| h / 4 = 0.007 (at 1.0, intercostal), and only within 0.005 of a
// breakpoint.
// The tables' ends jump to 0 (eq. 2.9-2.10: "0 otherwise"), from 0.45 (intercostal) and 0.74
// (diaphragm) at 1.2, 0.03 and 0.28 at 0.6: a fibre at an end has no equilibrium next to it,
// and Newton stagnates at the jump's force whatever the step (the sample's breathing cycle
// stalled at t = 1.57 s, |R| 0.0065 N at every cut-back, with 347 muscle elements beyond 1.15
// and 13 below 0.7). So each end goes on along its last segment's line and rounds off to 0
// where that line would reach it (the cubic f (1 - t)^2 (1 + t) over the width f / |slope|:
// intercostal to 1.341 and 0.565, diaphragm to 1.550 and 0.444): C1 throughout, at most 4/3
// as steep as the end segment (a first ramp over a fixed 0.1 was up to 3.5 times as steep, and
// its softening inverted elements along Newton directions). Inside [0.6, 1.2) the table is
// untouched.
struct ForceLength {
  // segment s covers [0.6 + 0.1 s, 0.7 + 0.1 s): f = slope[s] * lambda + intercept[s]
  std::array<double, 6> slope{}, intercept{};
  double smoothing = 0.01;  // width of the parabolic joins, in stretch; 0: the piecewise linear table
  bool end_ramps = true;    // the ends continued to 0 (above); false: the published jumps
  double value(double lambda) const;
  double slope_at(double lambda) const;
  double integral(double lambda) const;  // int_1^lambda f
};

const ForceLength& force_length(ForceLengthTable table);

}  // namespace pneuma::mechanics
