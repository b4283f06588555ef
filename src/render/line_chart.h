#pragma once
// Line and bar charts to PNG (VTK's chart module, rendered offscreen): for sweeps and reports.
#include <filesystem>
#include <string>
#include <vector>

namespace pneuma::render {

struct ChartSeries {
  std::string name;
  std::vector<double> x, y;
  bool dashed = false;  // e.g. the bounds of a target range
  int colour = -1;      // index into the palette; -1: the series' own position
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  int width = 900, height = 600;
  bool integer_x = false;  // ticks on whole numbers only (fragment numbers, rib numbers)
  bool bars = false;       // grouped bars (one group per x) instead of lines
};

// Throws pneuma::Error when no display can be had or the PNG cannot be written.
void render_line_chart(const LineChart& chart, const std::filesystem::path& png);

}  // namespace pneuma::render
