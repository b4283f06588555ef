#pragma once
// VTK XML files for meshes (the VTK adapter for I/O: VTK types stay in the .cpp).
//  mesh.vtu: points (mm, LPS), tetrahedra, cell data `label`;
//  surfaces.vtp: boundary and interface triangles, cell data `labels` (2 components: the
//  label on the side the normal leaves, the label on the other side; 0 = outside).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "meshing/tet_mesh.h"

namespace pneuma::io {

// Extra per-element arrays written beside `label` (model.vtu after the fibres stage).
struct CellFields {
  std::vector<std::pair<std::string, std::vector<int>>> ints;
  std::vector<std::pair<std::string, std::vector<double>>> scalars;
  std::vector<std::pair<std::string, std::vector<Eigen::Vector3d>>> vectors;
  std::vector<std::pair<std::string, std::vector<Eigen::Matrix3d>>> tensors;  // 9 components, row-major
};

// Per-node arrays (results: displacement, pressure, the model's node ids).
struct PointFields {
  std::vector<std::pair<std::string, std::vector<int>>> ints;
  std::vector<std::pair<std::string, std::vector<double>>> scalars;
  std::vector<std::pair<std::string, std::vector<Eigen::Vector3d>>> vectors;
};

void write_mesh_vtu(const meshing::TetMesh& mesh, const std::filesystem::path& file, const CellFields& extra = {},
                    const PointFields& point_fields = {});
void write_surfaces_vtp(const meshing::TetMesh& mesh, const std::filesystem::path& file);
// Reads mesh.vtu back (tetrahedra and `label`; with `extra`, also every other one-component
// integer, one-component double and three-component double cell array); throws InputError
// naming the file.
meshing::TetMesh read_mesh_vtu(const std::filesystem::path& file, CellFields* extra = nullptr);
// The same, and the point arrays too (one-component integer and double, three-component
// double): a solve's results .vtu with its `displacement` and `model_node`.
meshing::TetMesh read_mesh_vtu(const std::filesystem::path& file, CellFields* extra, PointFields* point_fields);

// A ParaView collection (.pvd) of one .vtu per time, `files` relative to the .pvd's folder.
void write_pvd(const std::filesystem::path& file, const std::vector<std::pair<double, std::string>>& files);
// Reads one back: each data set's time and file, the file resolved against the .pvd's folder,
// in the order listed. Throws InputError naming the file.
std::vector<std::pair<double, std::filesystem::path>> read_pvd(const std::filesystem::path& file);

}  // namespace pneuma::io
