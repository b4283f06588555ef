#pragma once
// The motion metrics of DESIGN.md ("Measurement definitions"), from any motion that can say
// how far given reference points moved: a simulation's nodal displacement, a registered
// 4D-CT's displacement field, a phantom's ground-truth field. One set of definitions for all.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "measure/rib_rotation.h"

namespace pneuma::measure {

// What is measured, in the reference state (end-expiration; LPS, mm).
struct MeasureReference {
  struct Rib {
    int side = 0;  // -1 right, +1 left
    int index = 0;
    std::vector<Eigen::Vector3d> points;  // bone nodes or voxel centres
  };
  std::vector<Rib> ribs;
  std::array<std::optional<Eigen::Vector3d>, 3> line_top;  // L1, L2, L3 on the upper diaphragm surface
  std::optional<Eigen::Vector3d> dome_apex;                // apex of the right dome (MTDDCD)
  std::optional<Eigen::Vector3d> sternum;                  // mid-sternum, point a
  std::vector<Eigen::Vector3d> sternal_load;               // the nodes of the CPR loading surface (landmarks.json sternal_loading)
  // The diaphragm's tetrahedra around line l (nodes renumbered): D_l is where the moved
  // surface crosses the line (diaphragm_line.h says why). Without one, D_l is the
  // displacement of the surface point line_top[l] itself.
  struct LinePatch {
    double x = 0, y = 0;  // the line
    std::vector<Eigen::Vector3d> points;
    std::vector<std::array<int, 4>> tets;
  };
  std::array<std::optional<LinePatch>, 3> line_patch;
  std::vector<std::string> notes;                          // what could not be found, and why

  // Every point above in one list (ribs in order, then L1-L3, apex, sternum, the loading
  // surface, the line patches' nodes; missing ones skipped): the list a motion is asked to
  // displace.
  std::vector<Eigen::Vector3d> all_points() const;
};

struct FrameMetrics {
  double time_s = 0;
  std::string name;
  struct Rib {
    int side = 0, index = 0;
    std::size_t points_used = 0;
    std::optional<RibRotation> rotation;
  };
  std::vector<Rib> ribs;
  std::array<std::optional<double>, 3> D_mm;  // craniocaudal displacement of the surface along L1-L3, positive caudal
  // A 4D-CT measured with its phase images: D_mm (and mtddcd_mm) is read off the images' lung floor
  // (diaphragm_image_line.h), and this is what the registered field alone gives, for comparison.
  std::array<std::optional<double>, 3> D_field_mm;
  std::optional<double> mtddcd_mm;            // positive caudal
  std::optional<double> mtddcd_field_mm;      // the same, of the registered field, where mtddcd_mm is read off images
  std::optional<Eigen::Vector3d> sternum_displacement_mm;
  std::optional<double> sternum_ventral_mm;
  // Mean dorsal displacement of the loading surface's points the motion reaches: where a CPR
  // force pushes (the solve shares it equally among them, so this is the force's work per newton).
  std::optional<double> sternal_load_dorsal_mm;
  std::optional<double> lung_volume_change_ml;
  std::optional<double> air_in_ml, alveolar_pressure_cmH2O, pleural_pressure_cmH2O;  // from a simulation's probes
  std::optional<double> heart_volume_change_ml, heart_pressure_mmHg;                 // from a CPR solve's probes
};

// `displacement[i]` moves reference.all_points()[i]; nullopt where the motion does not reach
// (a tissue left out of a solve, a point outside the field). A rib is measured when at least
// half of its points and three of them are reached.
FrameMetrics measure_frame(const MeasureReference& reference, const std::vector<std::optional<Eigen::Vector3d>>& displacement);

// metrics.json's "frames" and its per-quantity summary at the peak frame: for a CPR run (a
// frame with a heart volume) the peak compression, the largest dorsal displacement of the
// loading surface (else of point a); otherwise peak inspiration, the largest MTDDCD, else the largest lung volume change,
// else the last frame.
nlohmann::json frames_json(const std::vector<FrameMetrics>& frames);
std::size_t peak_frame(const std::vector<FrameMetrics>& frames);
nlohmann::json peak_summary_json(const std::vector<FrameMetrics>& frames);

// CSV tables: one row per frame and rib (ribs.csv), one row per frame (timeline.csv).
std::string ribs_csv(const std::vector<FrameMetrics>& frames);
std::string timeline_csv(const std::vector<FrameMetrics>& frames);

}  // namespace pneuma::measure
