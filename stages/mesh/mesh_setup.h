#pragma once
// From the mesh stage's parameters and inputs to what CGAL meshes: shared by the stage and by
// the benchmark's bare make_mesh_3 baseline, so both mesh the same domains with the same criteria.
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "meshing/tet_mesh.h"
#include "meshing/tissue_domains.h"

namespace pneuma::mesh_stage {

// id -> material group, from a Pneuma labels.json (InputError naming the file otherwise).
std::map<int, std::string> read_labels_json(const std::filesystem::path& file);

struct MeshSetup {
  meshing::MeshingDomains domains;
  meshing::MeshCriteria criteria;
};

MeshSetup mesh_setup(const LabelVolume& tissue, const std::map<int, std::string>& groups, const nlohmann::json& params);

}  // namespace pneuma::mesh_stage
