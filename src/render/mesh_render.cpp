#include "render/mesh_render.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkIntArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnstructuredGrid.h>

#include "core/error.h"
#include "render/offscreen_display.h"
#include "render/vtk_snapshot.h"

namespace pneuma::render {

namespace {

// An actor drawing `poly` with each cell coloured by its label (cell scalars) from the palette.
vtkNew<vtkActor> label_coloured_actor(vtkPolyData* poly, const Palette& palette) {
  vtkNew<vtkLookupTable> lut;
  fill_label_table(lut, palette);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(0, 255);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToMapScalars();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  return actor;
}

void show_coloured(vtkPolyData* poly, const Palette& palette, const std::vector<std::pair<Camera, std::filesystem::path>>& views,
                   int width, int height, const Eigen::Vector3d& centre) {
  vtkNew<vtkActor> actor = label_coloured_actor(poly, palette);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.15, 0.15, 0.15);
  actor->GetProperty()->SetLineWidth(0.6f);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  if (void* display = shared_x_display()) window->SetDisplayId(display);
  window->AddRenderer(renderer);
  window->SetSize(width, height);
  snapshot_views(renderer, window, centre, views, 1.2);
}

vtkNew<vtkPoints> to_vtk(const std::vector<Eigen::Vector3d>& points) {
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  p->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) p->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  return p;
}

void need_display() {
  std::string why;
  if (!ensure_display(why)) throw Error("3D rendering: " + why);
}

}  // namespace

void render_mesh_surfaces(const MeshView& m, const std::function<bool(int)>& show, const Palette& palette,
                          const std::vector<std::pair<Camera, std::filesystem::path>>& views, int width, int height) {
  need_display();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> colour;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto [a, b] = m.triangle_labels[t];
    const int side = show(a) ? a : (show(b) ? b : -1);
    if (side < 0) continue;
    const vtkIdType ids[3] = {m.triangles[t][0], m.triangles[t][1], m.triangles[t][2]};
    cells->InsertNextCell(3, ids);
    colour->InsertNextValue(side);
    for (int v : m.triangles[t]) {
      lo = lo.cwiseMin(m.points[static_cast<std::size_t>(v)]);
      hi = hi.cwiseMax(m.points[static_cast<std::size_t>(v)]);
    }
  }
  if (cells->GetNumberOfCells() == 0) throw Error("3D rendering: no surface to show");
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(to_vtk(m.points));
  poly->SetPolys(cells);
  poly->GetCellData()->SetScalars(colour);
  show_coloured(poly, palette, views, width, height, 0.5 * (lo + hi));
}

void render_mesh_clipped(const MeshView& m, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal, const Palette& palette,
                         const std::vector<std::pair<Camera, std::filesystem::path>>& views, int width, int height) {
  need_display();
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(to_vtk(m.points));
  vtkNew<vtkIntArray> colour;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : m.tets[t]) c += m.points[static_cast<std::size_t>(v)];
    if ((c / 4 - origin).dot(normal) > 0) continue;  // the near half is cut away
    const vtkIdType ids[4] = {m.tets[t][0], m.tets[t][1], m.tets[t][2], m.tets[t][3]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    colour->InsertNextValue(m.tet_label[t]);
    lo = lo.cwiseMin(c / 4);
    hi = hi.cwiseMax(c / 4);
  }
  if (grid->GetNumberOfCells() == 0) throw Error("3D rendering: the clipping plane leaves nothing");
  grid->GetCellData()->SetScalars(colour);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(grid);
  surface->Update();
  show_coloured(surface->GetOutput(), palette, views, width, height, 0.5 * (lo + hi));
}

void render_fibre_glyphs(const MeshView& m, const std::function<bool(int)>& context, const Glyphs& g, const Palette& palette,
                         const std::vector<std::pair<Camera, std::filesystem::path>>& views, int width, int height) {
  need_display();
  if (g.at.empty()) throw Error("3D rendering: no fibres to show");
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  // the context: a faint surface
  vtkNew<vtkCellArray> tris;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto [a, b] = m.triangle_labels[t];
    if (!context(a) && !context(b)) continue;
    const vtkIdType ids[3] = {m.triangles[t][0], m.triangles[t][1], m.triangles[t][2]};
    tris->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(to_vtk(m.points));
  surface->SetPolys(tris);
  vtkNew<vtkPolyDataMapper> surface_mapper;
  surface_mapper->SetInputData(surface);
  surface_mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> surface_actor;
  surface_actor->SetMapper(surface_mapper);
  surface_actor->GetProperty()->SetColor(0.75, 0.75, 0.75);
  surface_actor->GetProperty()->SetOpacity(0.25);
  renderer->AddActor(surface_actor);
  // the glyphs: one line per fibre, centred on its point
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> colour;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (std::size_t i = 0; i < g.at.size(); ++i) {
    const Eigen::Vector3d a = g.at[i] - 0.5 * g.length_mm * g.direction[i], b = g.at[i] + 0.5 * g.length_mm * g.direction[i];
    const vtkIdType ids[2] = {pts->InsertNextPoint(a.data()), pts->InsertNextPoint(b.data())};
    lines->InsertNextCell(2, ids);
    colour->InsertNextValue(g.label[i]);
    lo = lo.cwiseMin(g.at[i]);
    hi = hi.cwiseMax(g.at[i]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetLines(lines);
  poly->GetCellData()->SetScalars(colour);
  vtkNew<vtkActor> actor = label_coloured_actor(poly, palette);
  actor->GetProperty()->SetLineWidth(2.0f);
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  if (void* display = shared_x_display()) window->SetDisplayId(display);
  window->AddRenderer(renderer);
  window->SetSize(width, height);
  snapshot_views(renderer, window, 0.5 * (lo + hi), views, 1.2);
}

}  // namespace pneuma::render
