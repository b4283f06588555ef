// pneuma-sweep: see stages/sweep/spec.cpp and docs/solve.md.
#include <map>
#include <set>

#include <fmt/format.h>

#include "catalog.h"
#include "core/atomic_output.h"
#include "core/log.h"
#include "io/stage_cli.h"
#include "render/line_chart.h"
#include "simulation/fragment_sweep.h"

using namespace pneuma;

namespace {

// mean normalised displacement of the left and right lateral extremes of rib k, per fragment
render::ChartSeries rib_series(const std::vector<simulation::SweepRow>& rows, const std::string& layer, int k) {
  std::map<int, std::pair<double, int>> by_fragment;
  for (const auto& r : rows)
    if (r.layer == layer && (r.probe == fmt::format("rib_left_{}_lateral", k) || r.probe == fmt::format("rib_right_{}_lateral", k))) {
      auto& [sum, n] = by_fragment[r.fragment];
      sum += r.normalised;
      ++n;
    }
  render::ChartSeries s{fmt::format("rib {}", k), {}, {}};
  for (const auto& [f, v] : by_fragment) s.x.push_back(f), s.y.push_back(v.first / v.second);
  return s;
}

void run(StageContext& ctx) {
  std::vector<simulation::SweepRun> runs;
  for (const auto& f : ctx.inputs("probes")) runs.push_back(simulation::read_sweep_run(f));
  const std::string sternum = ctx.params()["sternum"].get<std::string>();
  const auto rows = simulation::sweep_table(runs, sternum);
  write_file_atomic(ctx.output("table"), simulation::sweep_csv(rows));
  std::set<std::string> layers;
  for (const auto& r : runs) layers.insert(r.layer);
  const auto dir = ctx.output("plots");
  for (const auto& layer : layers) {
    render::LineChart st{fmt::format("{} intercostal fragments: sternum", layer), "fragment (1 dorsal - 8 ventral)", "normalised cranial displacement", {}, 900, 600, true};
    render::ChartSeries s{"sternum", {}, {}};
    for (const auto& r : rows)
      if (r.layer == layer && r.probe == sternum) s.x.push_back(r.fragment), s.y.push_back(r.normalised);
    st.series.push_back(s);
    render::render_line_chart(st, dir / fmt::format("{}_sternum.png", layer));
    for (const auto& [lo, hi] : {std::pair{1, 5}, std::pair{6, 10}}) {
      render::LineChart c{fmt::format("{} intercostal fragments: ribs {}-{}, lateral extremes", layer, lo, hi), "fragment (1 dorsal - 8 ventral)",
                          "normalised cranial displacement", {}, 900, 600, true};
      for (int k = lo; k <= hi; ++k) {
        auto series = rib_series(rows, layer, k);
        if (!series.x.empty()) c.series.push_back(series);
      }
      if (!c.series.empty()) render::render_line_chart(c, dir / fmt::format("{}_ribs_{}_{}.png", layer, lo, hi));
    }
  }
  log::info("{} runs, {} layers, {} rows", runs.size(), layers.size(), rows.size());
}

}  // namespace

int main(int argc, char** argv) { return run_stage(sweep_stage_spec(), argc, argv, run); }
