#pragma once
// Compressible neo-Hookean solid for bone, costal cartilage, tendon (thesis §2.1.2: "isotropic
// elastic" with Lamé parameters; REFERENCES.md):
//   W = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2
//   S = mu (I - C^-1) + lambda ln J C^-1
//   C = lambda C^-1 (x) C^-1 + 2 (mu - lambda ln J) C^-1 (.) C^-1
// Reduces to linear elasticity with the same Lamé parameters at small strain.
#include <string>

#include "mechanics/materials/voigt.h"

namespace pneuma::mechanics {

struct NeoHookeanParams {
  double mu = 0;      // shear modulus, MPa, > 0 (bone 569.23, cartilage 65.38, tendon 5.18)
  double lambda = 0;  // Lamé's first parameter, MPa, >= 0 (bone 853.85, cartilage 98.08, tendon 10.05)
};

// Throws pneuma::Error naming `where` when a parameter is out of range or not finite.
void check(const NeoHookeanParams& p, const std::string& where);

// C: the right Cauchy-Green tensor, det C > 0.
StressTangent neo_hookean(const NeoHookeanParams& p, const Eigen::Matrix3d& C);

// The isochoric part alone, W = mu/2 (I1bar - 3), for an incompressible neo-Hookean solid under
// the mixed formulation (lambda unused): S = mu J^-2/3 (I - I1/3 C^-1), C = 2 mu d2I1bar/dC dC.
StressTangent isochoric_neo_hookean(const NeoHookeanParams& p, const Eigen::Matrix3d& C);

}  // namespace pneuma::mechanics
