#include "render/surface_render.h"

#include <vtkActor.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "render/offscreen_display.h"
#include "render/vtk_snapshot.h"

namespace pneuma::render {

void render_label_surfaces(const LabelVolume& labels, const std::vector<SurfaceGroup>& groups, const Palette& palette,
                           const std::vector<std::pair<Camera, std::filesystem::path>>& views, int width, int height) {
  std::string why;
  if (!ensure_display(why)) throw Error("3D rendering: " + why);
  const Grid& g = labels.grid;
  vtkNew<vtkImageData> image;
  image->SetDimensions(g.size[0], g.size[1], g.size[2]);
  image->SetSpacing(g.spacing.x(), g.spacing.y(), g.spacing.z());
  image->SetOrigin(g.origin.x(), g.origin.y(), g.origin.z());
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::memcpy(image->GetScalarPointer(), labels.data.data(), labels.data.size());

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkLookupTable> lut;
  fill_label_table(lut, palette);
  for (const auto& group : groups) {
    vtkNew<vtkDiscreteFlyingEdges3D> contour;
    contour->SetInputData(image);
    int n = 0;
    for (int l : group.labels)
      if (std::find(labels.data.begin(), labels.data.end(), static_cast<std::uint8_t>(l)) != labels.data.end())
        contour->SetValue(n++, l);
    if (n == 0) continue;
    contour->ComputeScalarsOn();
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputConnection(contour->GetOutputPort());
    smooth->SetNumberOfIterations(15);
    smooth->SetPassBand(0.05);
    smooth->NonManifoldSmoothingOn();
    smooth->NormalizeCoordinatesOn();
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(smooth->GetOutputPort());
    normals->SetFeatureAngle(80);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(normals->GetOutputPort());
    mapper->SetLookupTable(lut);
    mapper->SetScalarRange(0, 255);
    mapper->SetColorModeToMapScalars();
    mapper->ScalarVisibilityOn();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetOpacity(group.opacity);
    actor->GetProperty()->SetSpecular(0.2);
    renderer->AddActor(actor);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  if (void* display = shared_x_display()) window->SetDisplayId(display);
  window->AddRenderer(renderer);
  window->SetSize(width, height);
  const Eigen::Vector3d centre = g.origin + 0.5 * Eigen::Vector3d((g.size[0] - 1) * g.spacing.x(), (g.size[1] - 1) * g.spacing.y(),
                                                                   (g.size[2] - 1) * g.spacing.z());
  snapshot_views(renderer, window, centre, views);
}

}  // namespace pneuma::render
