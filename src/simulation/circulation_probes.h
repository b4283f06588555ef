#pragma once
// The CPR quantities of a solve with a circulation (thesis §5.2), one row per converged step:
// the heart's volume change from its deformed elements, the mean blood (pore) pressure in the
// heart, and per Windkessel circuit the flow into it over the step, the volume that has gone
// into it and the pressure at its compliance. Coupled conservation: the volume the heart lost
// is the volume that went into the circuits (the mixture is incompressible).
#include <string>
#include <vector>

#include "mechanics/assembly/mechanics_problem.h"

namespace pneuma::simulation {

struct CirculationSample {
  double heart_volume_change_mL = 0;
  double heart_pressure_mmHg = 0;
  std::vector<double> flow_mL_s;                 // per circuit, out of the heart
  std::vector<double> volume_mL;                 // per circuit, cumulative
  std::vector<double> compliance_pressure_mmHg;  // per circuit
};

class CirculationProbes {
 public:
  explicit CirculationProbes(const mechanics::MechanicsProblem& pb);
  bool active() const { return !circuits_.empty(); }
  const std::vector<std::string>& circuit_names() const { return names_; }
  std::string csv_header() const;  // ",heart_volume_change_mL,..." (leading comma)
  std::string csv_row(const CirculationSample& s) const;
  CirculationSample at_rest() const;
  // after a converged step (the volume that left over it is added)
  CirculationSample step(const mechanics::MechanicsState& now, const mechanics::StepTime& when);

 private:
  const mechanics::MechanicsProblem& pb_;
  std::vector<int> circuits_;       // outlet indices with a Windkessel
  std::vector<std::string> names_;  // theirs
  std::vector<int> heart_;          // the elements of the porous tissue(s) they drain
  std::vector<double> volume_out_;  // mm^3 per circuit
  double heart_volume0_ = 0;
};

}  // namespace pneuma::simulation
