#include "imaging/itk_demons.h"
#include "imaging/itk_float_image.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <itkCommand.h>
#include <itkDiffeomorphicDemonsRegistrationFilter.h>
#include <itkMultiResolutionPDEDeformableRegistration.h>
#include <itkVector.h>

namespace pneuma::imaging::detail {

namespace {

using Image = itk::Image<float, 3>;
using Field = itk::Image<itk::Vector<float, 3>, 3>;
using Demons = itk::DiffeomorphicDemonsRegistrationFilter<Image, Image, Field>;
using MultiResolution = itk::MultiResolutionPDEDeformableRegistration<Image, Image, Field, float>;

// Reports each iteration of the demons filter.
class IterationObserver : public itk::Command {
 public:
  using Self = IterationObserver;
  using Superclass = itk::Command;
  using Pointer = itk::SmartPointer<Self>;
  itkNewMacro(Self)  // no ";": the macro ends in a function body
  std::function<void(unsigned, unsigned, double)> callback;
  const MultiResolution* multi = nullptr;
  unsigned iteration = 0, level = 0, total = 0;
  void Execute(itk::Object* caller, const itk::EventObject& event) override { Execute(static_cast<const itk::Object*>(caller), event); }
  void Execute(const itk::Object* caller, const itk::EventObject& event) override {
    if (!itk::IterationEvent().CheckEvent(&event)) return;
    const auto* demons = dynamic_cast<const Demons*>(caller);
    if (!demons) return;
    if (multi->GetCurrentLevel() != level) level = multi->GetCurrentLevel(), iteration = 0;
    ++iteration;
    ++total;
    if (callback) callback(level, iteration, demons->GetMetric());
  }
};

}  // namespace

std::vector<float> demons_register_raw(const RawGrid& grid, const std::vector<float>& fixed, const std::vector<float>& moving,
                                       const RawDemonsSettings& s, RawDemonsReport* report,
                                       const std::function<void(unsigned, unsigned, double)>& progress, const std::vector<float>& initial) {
  const std::size_t n = voxel_count(grid);
  if (fixed.size() != n || moving.size() != n) throw std::invalid_argument("demons: the images do not fill the grid");
  if (!initial.empty() && initial.size() != 3 * n) throw std::invalid_argument("demons: the initial field does not fill the grid");
  if (s.iterations.size() != s.levels) throw std::invalid_argument("demons: one iteration count per level is needed");
  auto f = windowed_float_image(grid, fixed, s.intensity_low, s.intensity_high);
  auto m = windowed_float_image(grid, moving, s.intensity_low, s.intensity_high);
  auto demons = Demons::New();
  demons->SetStandardDeviations(s.field_sigma_voxels);
  demons->SetSmoothDisplacementField(s.field_sigma_voxels > 0);
  demons->SetSmoothUpdateField(s.update_sigma_voxels > 0);
  if (s.update_sigma_voxels > 0) demons->SetUpdateFieldStandardDeviations(s.update_sigma_voxels);
  demons->SetMaximumUpdateStepLength(s.max_step_voxels);
  demons->SetUseFirstOrderExp(s.first_order_exp);
  demons->SetIntensityDifferenceThreshold(s.intensity_threshold);
  demons->SetUseGradientType(Demons::GradientType::Symmetric);
  auto multi = MultiResolution::New();
  multi->SetRegistrationFilter(demons);
  multi->SetNumberOfLevels(s.levels);
  MultiResolution::NumberOfIterationsType its(s.levels);
  for (unsigned l = 0; l < s.levels; ++l) its[l] = s.iterations[l];
  multi->SetNumberOfIterations(its);
  multi->SetFixedImage(f);
  multi->SetMovingImage(m);
  Field::Pointer start;
  if (!initial.empty()) {
    start = Field::New();
    start->CopyInformation(f);
    start->SetRegions(f->GetLargestPossibleRegion());
    start->Allocate();
    auto* v = start->GetBufferPointer();
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned a = 0; a < 3; ++a) v[i][a] = initial[3 * i + a];
    multi->SetArbitraryInitialDisplacementField(start);
  }
  auto observer = IterationObserver::New();
  observer->callback = progress;
  observer->multi = multi;
  demons->AddObserver(itk::IterationEvent(), observer);
  multi->Update();
  const Field* field = multi->GetOutput();
  std::vector<float> out(3 * n);
  const auto* v = field->GetBufferPointer();
  for (std::size_t i = 0; i < n; ++i)
    for (unsigned a = 0; a < 3; ++a) out[3 * i + a] = v[i][a];
  if (report) {
    report->final_metric = demons->GetMetric();
    report->iterations_run = observer->total;
  }
  return out;
}

}  // namespace pneuma::imaging::detail
