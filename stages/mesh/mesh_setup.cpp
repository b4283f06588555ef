#include "mesh_setup.h"

#include <fmt/format.h>

#include "core/atomic_output.h"
#include "core/error.h"

namespace pneuma::mesh_stage {

std::map<int, std::string> read_labels_json(const std::filesystem::path& file) {
  std::map<int, std::string> out;
  try {
    const auto j = nlohmann::json::parse(read_file(file));
    for (const auto& l : j.at("labels")) out[l.at("id").get<int>()] = l.at("material_group").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a Pneuma labels.json ({})", file.string(), e.what()));
  }
  return out;
}

MeshSetup mesh_setup(const LabelVolume& tissue, const std::map<int, std::string>& groups, const nlohmann::json& p) {
  MeshSetup s;
  meshing::MeshCriteria& c = s.criteria;
  c.facet_angle = p["facet_angle"];
  c.facet_size = p["facet_size"];
  c.facet_distance = p["facet_distance"];
  c.cell_radius_edge_ratio = p["cell_radius_edge_ratio"];
  c.cell_size = p["cell_size"];
  c.size_scale = p["size_scale"];
  c.exude = p["exude"];
  c.perturb = p["perturb"];
  c.seed = p["seed"].get<unsigned>();
  const auto& by_group = p["cell_size_by_group"];
  if (!by_group.is_object()) throw UsageError("parameter 'cell_size_by_group': expected a mapping of material group to size (mm)");
  for (const auto& [group, size] : by_group.items())
    if (!size.is_number() || !(size.get<double>() > 0))
      throw UsageError(fmt::format("parameter 'cell_size_by_group': {} must be a positive number (mm)", group));
  for (const auto& [id, group] : groups)
    if (by_group.contains(group)) c.cell_size_per_label[id] = by_group[group].get<double>();

  if (p["merge_thin_layers"].get<bool>()) s.domains = meshing::thorax_meshing_domains(tissue);
  else s.domains.image = tissue;
  // the pleural layer is the lung's outer layer of elements: make those thin
  for (const auto& [lung, pleura] : s.domains.pleura_of_lung)
    c.graded_per_label[lung] = {p["pleura_thickness"].get<double>(), p["lung_size_growth"].get<double>()};
  return s;
}

}  // namespace pneuma::mesh_stage
