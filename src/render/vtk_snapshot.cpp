#include "render/vtk_snapshot.h"

#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include "core/atomic_output.h"

namespace pneuma::render {

void fill_label_table(vtkLookupTable* lut, const Palette& palette) {
  lut->SetNumberOfTableValues(256);
  lut->SetTableRange(0, 255);
  for (int l = 0; l < 256; ++l) {
    const Colour c = palette(l);
    lut->SetTableValue(l, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
  }
  lut->Build();
}

void snapshot_views(vtkRenderer* renderer, vtkRenderWindow* window, const Eigen::Vector3d& centre,
                    const std::vector<std::pair<Camera, std::filesystem::path>>& views, double zoom) {
  for (const auto& [cam, file] : views) {
    vtkCamera* c = renderer->GetActiveCamera();
    c->SetFocalPoint(centre.x(), centre.y(), centre.z());
    c->SetPosition(centre.x() + 1000 * cam.direction[0], centre.y() + 1000 * cam.direction[1], centre.z() + 1000 * cam.direction[2]);
    c->SetViewUp(cam.up[0], cam.up[1], cam.up[2]);
    renderer->ResetCamera();
    c->Zoom(zoom);
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->Update();
    AtomicOutput out(file);
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(out.temp_path().c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    out.commit();
  }
}

}  // namespace pneuma::render
