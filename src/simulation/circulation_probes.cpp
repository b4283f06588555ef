#include "simulation/circulation_probes.h"

#include <algorithm>

#include <fmt/format.h>

#include "simulation/element_measures.h"
#include "simulation/scenario.h"

namespace pneuma::simulation {

CirculationProbes::CirculationProbes(const mechanics::MechanicsProblem& pb) : pb_(pb) {
  const auto& m = pb.model();
  std::vector<int> laws;
  for (std::size_t k = 0; k < m.outlets.size(); ++k) {
    if (!m.outlets[k].windkessel) continue;
    circuits_.push_back(static_cast<int>(k));
    names_.push_back(m.outlets[k].name);
    laws.push_back(m.outlets[k].law);
  }
  for (std::size_t e = 0; e < m.tets.size(); ++e)  // the outlets' laws are porous (MechanicsProblem checks)
    if (std::find(laws.begin(), laws.end(), m.law_of[e]) != laws.end()) heart_.push_back(static_cast<int>(e));
  volume_out_.assign(circuits_.size(), 0.0);
  heart_volume0_ = deformed_volume(pb, heart_, pb.initial_state());
}

std::string CirculationProbes::csv_header() const {
  std::string h = ",heart_volume_change_mL,heart_pressure_mmHg";
  for (const auto& n : names_) h += fmt::format(",{0}_flow_mL_s,{0}_volume_mL,{0}_compliance_pressure_mmHg", n);
  return h;
}

std::string CirculationProbes::csv_row(const CirculationSample& s) const {
  std::string r = fmt::format(",{:.9g},{:.9g}", s.heart_volume_change_mL, s.heart_pressure_mmHg);
  for (std::size_t i = 0; i < names_.size(); ++i) r += fmt::format(",{:.9g},{:.9g},{:.9g}", s.flow_mL_s[i], s.volume_mL[i], s.compliance_pressure_mmHg[i]);
  return r;
}

CirculationSample CirculationProbes::at_rest() const {
  CirculationSample s;
  s.flow_mL_s.assign(circuits_.size(), 0.0);
  s.volume_mL.assign(circuits_.size(), 0.0);
  s.compliance_pressure_mmHg.assign(circuits_.size(), 0.0);
  return s;
}

CirculationSample CirculationProbes::step(const mechanics::MechanicsState& now, const mechanics::StepTime& when) {
  CirculationSample s = at_rest();
  s.heart_volume_change_mL = (deformed_volume(pb_, heart_, now) - heart_volume0_) * 1e-3;
  s.heart_pressure_mmHg = mean_pressure(pb_, heart_, now) / kMmHgInMPa;
  for (std::size_t i = 0; i < circuits_.size(); ++i) {
    const double out = pb_.outlet_outflow(now, when, circuits_[i]);
    volume_out_[i] += out;
    s.flow_mL_s[i] = when.dt > 0 ? out / when.dt * 1e-3 : 0.0;
    s.volume_mL[i] = volume_out_[i] * 1e-3;
    s.compliance_pressure_mmHg[i] = now.circuit(pb_.circuit_index(circuits_[i])) / kMmHgInMPa;
  }
  return s;
}

}  // namespace pneuma::simulation
