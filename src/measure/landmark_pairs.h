#pragma once
// Landmark pairs: the same anatomical points in a reference and a moved state.
//  DIR-Lab text (Castillo et al. 2009): one landmark a line, "x y z" (tabs or spaces), 1-based
//  voxel indices, z increasing caudally; millimetres come from the case's voxel spacing.
//  Pneuma CSV: a header naming x_ref,y_ref,z_ref,x,y,z (mm, LPS), one pair a line.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace pneuma::measure {

// DIR-Lab points in mm: ((i-1) sx, (j-1) sy, -(k-1) sz), so +z is cranial as in LPS. Throws
// InputError naming the file and line.
std::vector<Eigen::Vector3d> read_dirlab_points(const std::filesystem::path& file, const Eigen::Vector3d& spacing_mm);
// The same from the file's text; `source` names it in messages.
std::vector<Eigen::Vector3d> parse_dirlab_points(const std::string& text, const std::string& source, const Eigen::Vector3d& spacing_mm);

struct LandmarkPairs {
  std::vector<Eigen::Vector3d> reference, moved;
};
LandmarkPairs read_landmark_csv(const std::filesystem::path& file);
LandmarkPairs parse_landmark_csv(const std::string& text, const std::string& source);

struct DisplacementStats {
  std::size_t count = 0;
  double mean_mm = 0, sd_mm = 0, max_mm = 0;  // 3D displacement magnitude; SD with n - 1
  double mean_craniocaudal_mm = 0;            // mean |dz|
};
DisplacementStats displacement_stats(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& moved);

// The statistics of all pairs and of the apical and basal thirds (the reference points'
// craniocaudal extent split in three equal bands).
nlohmann::json landmark_stats_json(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& moved);

}  // namespace pneuma::measure
