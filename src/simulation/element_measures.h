#pragma once
// Volume and mean pressure of a set of elements at a state: what the breathing and circulation
// probes report for the lungs, the pleural layer and the heart.
#include <vector>

#include "mechanics/assembly/mechanics_problem.h"

namespace pneuma::simulation {

// the deformed volume of the elements (mm^3): the volume inside their deformed outer surface
double deformed_volume(const mechanics::MechanicsProblem& pb, const std::vector<int>& elements, const mechanics::MechanicsState& s);

// the reference-volume-weighted mean of the elements' own pressure field (MPa; 0 for none)
double mean_pressure(const mechanics::MechanicsProblem& pb, const std::vector<int>& elements, const mechanics::MechanicsState& s);

}  // namespace pneuma::simulation
