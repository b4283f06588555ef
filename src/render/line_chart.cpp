#include "render/line_chart.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include "core/error.h"
#include "render/offscreen_display.h"

namespace pneuma::render {

namespace {
// a palette that stays apart for up to ten series (Tableau 10)
constexpr std::array<std::array<unsigned char, 3>, 10> kColours = {{{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189},
                                                                     {140, 86, 75}, {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}}};
}  // namespace

void render_line_chart(const LineChart& chart, const std::filesystem::path& png) {
  std::string why;
  if (!ensure_display(why)) throw Error("cannot draw " + png.string() + ": " + why);
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1, 1, 1);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  if (void* display = shared_x_display()) view->GetRenderWindow()->SetDisplayId(display);
  view->GetRenderWindow()->SetSize(chart.width, chart.height);
  vtkNew<vtkChartXY> xy;
  view->GetScene()->AddItem(xy);
  xy->SetTitle(chart.title);
  xy->GetTitleProperties()->SetFontSize(18);
  xy->GetAxis(vtkAxis::BOTTOM)->SetTitle(chart.x_label);
  xy->GetAxis(vtkAxis::LEFT)->SetTitle(chart.y_label);
  xy->SetShowLegend(chart.series.size() > 1);
  xy->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  xy->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (std::size_t k = 0; k < chart.series.size(); ++k) {
    const ChartSeries& s = chart.series[k];
    if (s.x.size() != s.y.size()) throw Error("chart '" + chart.title + "': series '" + s.name + "' has x and y of different lengths");
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(s.name.c_str());
    for (std::size_t i = 0; i < s.x.size(); ++i) x->InsertNextValue(s.x[i]), y->InsertNextValue(s.y[i]);
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table);
    const bool as_bars = chart.bars && !s.dashed;  // a dashed series is a reference line, even among bars
    vtkPlot* line = xy->AddPlot(as_bars ? vtkChart::BAR : vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    const std::size_t colour = s.colour >= 0 ? static_cast<std::size_t>(s.colour) : k;
    const auto& c = kColours[colour % kColours.size()];
    line->SetColor(c[0], c[1], c[2], 255);
    if (!as_bars) line->SetWidth(2.0);
    if (s.dashed) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    if (auto* points = vtkPlotPoints::SafeDownCast(line)) points->SetMarkerStyle(s.dashed ? vtkPlotPoints::NONE : vtkPlotPoints::CIRCLE);
  }
  // Head room above the data, so the legend (top right, inside) does not cover it.
  if (chart.series.size() > 1) {
    double lo = 1e300, hi = -1e300;
    for (const auto& s : chart.series)
      for (double y : s.y) lo = std::min(lo, y), hi = std::max(hi, y);
    if (lo <= hi) {
      if (chart.bars) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
      const double span = std::max(hi - lo, 1e-9);
      const double room = 0.12 * span * static_cast<double>(std::min<std::size_t>(chart.series.size(), 6));
      vtkAxis* left = xy->GetAxis(vtkAxis::LEFT);
      left->SetBehavior(vtkAxis::FIXED);
      left->SetRange(chart.bars && lo >= 0 ? lo : lo - 0.05 * span, hi + room);
    }
  }
  if (chart.integer_x) {
    double lo = 1e300, hi = -1e300;
    for (const auto& s : chart.series)
      for (double x : s.x) lo = std::min(lo, x), hi = std::max(hi, x);
    vtkNew<vtkDoubleArray> ticks;
    for (double x = std::ceil(lo); x <= hi; x += 1) ticks->InsertNextValue(x);
    if (ticks->GetNumberOfTuples() > 0) xy->GetAxis(vtkAxis::BOTTOM)->SetCustomTickPositions(ticks);
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(png.string().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0) throw Error("cannot write " + png.string());
}

}  // namespace pneuma::render
