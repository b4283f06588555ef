#pragma once
// Offscreen pictures of a tetrahedral mesh through VTK: its interface surfaces coloured by
// tissue, and the volume cut open by a plane (whole tetrahedra, edges drawn).
#include <array>
#include <filesystem>
#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "render/surface_render.h"

namespace pneuma::render {

struct MeshView {
  const std::vector<Eigen::Vector3d>& points;
  const std::vector<std::array<int, 4>>& tets;
  const std::vector<int>& tet_label;
  const std::vector<std::array<int, 3>>& triangles;
  const std::vector<std::array<int, 2>>& triangle_labels;
};

// Triangles with a side whose label `show` accepts, coloured by that side, edges drawn.
void render_mesh_surfaces(const MeshView& mesh, const std::function<bool(int)>& show, const Palette& palette,
                          const std::vector<std::pair<Camera, std::filesystem::path>>& views, int width = 900, int height = 900);

// Tetrahedra on the far side of the plane (origin, normal pointing at the viewer), as whole cells.
void render_mesh_clipped(const MeshView& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal, const Palette& palette,
                         const std::vector<std::pair<Camera, std::filesystem::path>>& views, int width = 900, int height = 900);

// Fibre directions as short line glyphs at the given points, coloured by label, over a faint
// context surface (triangles with a side `context` accepts, grey, translucent).
struct Glyphs {
  std::vector<Eigen::Vector3d> at;
  std::vector<Eigen::Vector3d> direction;  // unit
  std::vector<int> label;
  double length_mm = 6;
};
void render_fibre_glyphs(const MeshView& context_mesh, const std::function<bool(int)>& context, const Glyphs& glyphs,
                         const Palette& palette, const std::vector<std::pair<Camera, std::filesystem::path>>& views, int width = 900,
                         int height = 900);

}  // namespace pneuma::render
