#pragma once
// The mesh stage's quality gates and report: what is measured, against what, and which
// failures stop the stage. Kept apart from the meshing so each gate is one readable rule.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/volume.h"
#include "meshing/tet_mesh.h"
#include "meshing/tissue_domains.h"

namespace pneuma::mesh_stage {

struct GateSettings {
  double min_dihedral_deg = 5;
  double volume_tolerance = 0.05;
  double thick_voxels = 3;  // the volume gate applies to domains at least this thick
};

struct GateResult {
  nlohmann::json report;              // per label and per domain numbers, and every gate
  std::vector<std::string> failures;  // empty: the mesh may be written
  std::vector<std::string> warnings;  // labels too thin to mesh at these sizes
};

// Mean thickness in voxels of each label, exact for a slab: t = 2 / (1 - s), where s is the
// fraction of the label's voxels whose six neighbours all carry the label.
std::map<int, double> label_thickness_voxels(const LabelVolume& labels);

GateResult check_mesh(const meshing::MeshQuality& quality, const LabelVolume& tissue,
                      const meshing::MeshingDomains& domains, const GateSettings& settings);

}  // namespace pneuma::mesh_stage
