#pragma once
// An FEBio 4.0 input deck (.feb XML) of a mechanics model, so that a Pneuma result can be
// cross-checked in FEBio: nodes, tetrahedra by material, fixed and prescribed node sets,
// follower pressures, dead tractions, nodal forces, load curves and muscle fibre axes.
//
// The compressible neo-Hookean law is FEBio's "neo-Hookean" exactly (same energy). FEBio has no
// Hill-type muscle of thesis eq. 2.11-2.16; a muscle is written as an uncoupled solid mixture of
// a Mooney-Rivlin matrix with the same initial shear modulus (c1 = b c) and FEBio's prescribed
// uniaxial active contraction (T0 gamma alpha(t) along the fibre, f_CE taken as 1, no passive
// fibre), and J = 1 becomes FEBio's penalty k = 1000 mu. Each such approximation is listed in
// `approximations` and written as a comment at the top of the deck.
#include <string>
#include <vector>

#include "mechanics/assembly/fe_model.h"
#include "mechanics/solver/newton.h"
#include "mechanics/solver/time_stepper.h"

namespace pneuma::simulation {

struct FebioDeck {
  std::string xml;
  std::vector<std::string> approximations;
  int materials = 0;
};

FebioDeck export_febio(const mechanics::FeModel& model, const mechanics::TimeSettings& time, const mechanics::NewtonSettings& newton,
                       const std::string& title);

}  // namespace pneuma::simulation
