#pragma once
// Force-length relations of the Hill-type muscle (thesis §2.1.2), dimensionless, as functions
// of the fibre stretch lambda:
//   passive parallel element, eq. 2.6-2.7 (see PassiveFibreParams for the units of A);
//   active contractile element, eq. 2.9 (intercostal) and 2.10 (diaphragm): piecewise linear on
//   0.6 <= lambda < 1.2 (baboon data), 0 outside.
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

struct ForceLength {
  // segment s covers [0.6 + 0.1 s, 0.7 + 0.1 s): f = slope[s] * lambda + intercept[s]
  std::array<double, 6> slope{}, intercept{};
  double value(double lambda) const;
  double slope_at(double lambda) const;
  double integral(double lambda) const;  // int_1^lambda f
};

const ForceLength& force_length(ForceLengthTable table);

}  // namespace pneuma::mechanics
