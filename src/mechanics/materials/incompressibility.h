#pragma once
// The pressure part of the mixed (u, p) formulation for the incompressible tissues (thesis
// eq. 2.1-2.3, with p the hydrostatic pressure, positive in compression). Per reference volume
//   Pi_vol(C, p) = -p (J - 1) - p^2 / (2 kappa)
// kappa = infinity enforces J = 1 (the thesis's constraint; it writes det C - 1, which has the
// same solutions); a finite kappa is a nearly incompressible option. Then
//   S_vol = -p J C^-1,   C_vol = -p J (C^-1 (x) C^-1 - 2 C^-1 (.) C^-1),   dS_vol/dp = -J C^-1.
// The constraint residual per reference volume is -(J - 1) - p / kappa.
#include "mechanics/materials/voigt.h"

namespace pneuma::mechanics {

struct PressureResponse {
  Eigen::Matrix3d stress;       // S_vol
  Mat6 tangent;                 // C_vol
  Eigen::Matrix3d stress_by_p;  // dS_vol / dp
  double constraint;            // -(J - 1), without the p / kappa term (a mass matrix term)
};

PressureResponse pressure_response(const Eigen::Matrix3d& C, double p);

}  // namespace pneuma::mechanics
