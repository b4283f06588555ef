#include "simulation/breathing_probes.h"

#include <fmt/format.h>

#include "anatomy/label_schema.h"
#include "simulation/element_measures.h"
#include "simulation/scenario.h"

namespace pneuma::simulation {

using mechanics::MechanicsState;

BreathingProbes::BreathingProbes(const mechanics::MechanicsProblem& pb, const std::vector<int>& labels, double rest_pleural_pressure)
    : pb_(pb), rest_pleural_(rest_pleural_pressure) {
  const auto& m = pb.model();
  for (std::size_t e = 0; e < m.tets.size(); ++e) {
    const auto l = static_cast<std::uint8_t>(labels[e]);
    const bool has_p = m.laws[static_cast<std::size_t>(m.law_of[e])].has_pressure();
    if (schema::is_lung(l)) lung_.push_back(static_cast<int>(e));
    else if ((l == schema::kPleuraLeft || l == schema::kPleuraRight) && has_p) pleura_.push_back(static_cast<int>(e));
  }
  lung_volume0_ = volume(lung_, pb.initial_state());
  pleura_volume0_ = volume(pleura_, pb.initial_state());
}

double BreathingProbes::volume(const std::vector<int>& elements, const MechanicsState& s) const { return deformed_volume(pb_, elements, s); }

double BreathingProbes::mean_pressure(const std::vector<int>& elements, const MechanicsState& s) const {
  return simulation::mean_pressure(pb_, elements, s);
}

std::string BreathingProbes::csv_header() {
  return ",lung_volume_change_mL,air_in_mL,alveolar_pressure_cmH2O,pleural_pressure_cmH2O,pleural_volume_change_percent";
}

std::string BreathingProbes::csv_row(const BreathingSample& s) {
  return fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", s.lung_volume_change_mL, s.air_in_mL, s.alveolar_pressure_cmH2O, s.pleural_pressure_cmH2O,
                     s.pleural_volume_change_percent);
}

BreathingSample BreathingProbes::at_rest() const {
  BreathingSample b;
  b.pleural_pressure_cmH2O = has_pleura() ? rest_pleural_ / kCmH2OInMPa : 0.0;
  return b;
}

BreathingSample BreathingProbes::step(const MechanicsState& now, const mechanics::StepTime& when) {
  for (int k = 0; k < static_cast<int>(pb_.model().outlets.size()); ++k)
    if (!pb_.model().outlets[static_cast<std::size_t>(k)].windkessel) air_in_ -= pb_.outlet_outflow(now, when, k);  // airways, not the circulation
  BreathingSample b;
  b.lung_volume_change_mL = (volume(lung_, now) - lung_volume0_) * 1e-3;
  b.air_in_mL = air_in_ * 1e-3;
  if (has_lungs()) b.alveolar_pressure_cmH2O = mean_pressure(lung_, now) / kCmH2OInMPa;
  if (has_pleura()) {
    b.pleural_pressure_cmH2O = (rest_pleural_ + mean_pressure(pleura_, now)) / kCmH2OInMPa;
    b.pleural_volume_change_percent = 100 * (volume(pleura_, now) / pleura_volume0_ - 1);
  }
  return b;
}

}  // namespace pneuma::simulation
