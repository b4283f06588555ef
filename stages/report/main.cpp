// pneuma-report: see stages/report/spec.cpp and docs/report.md.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "catalog.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/log.h"
#include "io/json_file.h"
#include "io/stage_cli.h"
#include "render/line_chart.h"
#include "report/html.h"
#include "report/load_budget_table.h"
#include "report/validation_targets.h"
#include "validation_targets_yaml.h"
#include "core/version.h"

namespace fs = std::filesystem;
using namespace pneuma;
using report::escape;

namespace {

std::string read_bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::optional<double> num(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}

std::string fmt_value(const std::optional<double>& v, int digits = 2) { return v ? fmt::format("{:.{}f}", *v, digits) : "—"; }

std::string band(const report::Target& t) {
  const std::string u = t.unit.empty() ? "" : " " + t.unit;
  if (t.low && t.high) return fmt::format("{:g} to {:g}{}", *t.low, *t.high, u);
  if (t.low) return fmt::format("≥ {:g}{}", *t.low, u);
  return fmt::format("≤ {:g}{}", *t.high, u);
}

// Charts go to a scratch folder beside the report and come back as inline PNGs.
class Charts {
 public:
  explicit Charts(fs::path dir) : dir_(std::move(dir)) { fs::create_directories(dir_); }
  ~Charts() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string draw(const render::LineChart& chart, const std::string& alt) {
    const fs::path png = dir_ / fmt::format("chart_{}.png", count_++);
    render::render_line_chart(chart, png);
    return "<figure>" + report::inline_png(read_bytes(png), alt, chart.width) + "</figure>";
  }

 private:
  fs::path dir_;
  int count_ = 0;
};

// A frame series of one motion: (time, value) where the value exists.
render::ChartSeries series(const nlohmann::json& m, const std::string& name, int colour, const std::function<std::optional<double>(const nlohmann::json&)>& value) {
  render::ChartSeries s{.name = name, .x = {}, .y = {}, .dashed = false, .colour = colour};
  for (const auto& f : m.value("frames", nlohmann::json::array()))
    if (const auto v = value(f)) s.x.push_back(f["time_s"].get<double>()), s.y.push_back(*v);
  return s;
}

render::ChartSeries level(const std::string& name, double y, double x0, double x1) {
  return {.name = name, .x = {x0, x1}, .y = {y, y}, .dashed = true, .colour = 7};
}

std::pair<double, double> time_span(const std::vector<nlohmann::json>& metrics) {
  double lo = 1e300, hi = -1e300;
  for (const auto& m : metrics)
    for (const auto& f : m.value("frames", nlohmann::json::array())) lo = std::min(lo, f["time_s"].get<double>()), hi = std::max(hi, f["time_s"].get<double>());
  if (lo > hi) return {0, 1};
  return {lo, hi};
}

std::optional<double> rib_value(const nlohmann::json& frame, const std::string& side, int index, const char* key) {
  for (const auto& r : frame.value("ribs", nlohmann::json::array()))
    if (r.value("side", std::string()) == side && r.value("index", 0) == index) return num(r, key);
  return std::nullopt;
}

std::optional<double> rib_mean_sides(const nlohmann::json& frame, int index, const char* key) {
  const auto a = rib_value(frame, "right", index, key), b = rib_value(frame, "left", index, key);
  if (a && b) return (*a + *b) / 2;
  return a ? a : b;
}

// A CPR solve's metrics (pneuma-measure's "cpr" block): its peak is the peak compression, and
// the breathing sections (ribs, diaphragm) leave it out.
bool is_cpr(const nlohmann::json& m) { return m.contains("cpr") && m["cpr"].is_object(); }
// Each motion keeps the colour of its place on the command line throughout the page.
int colour_of(const nlohmann::json& m) { return m.value("colour", 0); }
std::string name_of(const nlohmann::json& m) { return m["name"].get<std::string>(); }

// One CPR curve of a run, at every step: series[key] over series["time_s"].
render::ChartSeries cpr_series(const nlohmann::json& m, const std::string& key) {
  render::ChartSeries s{.name = name_of(m), .x = {}, .y = {}, .dashed = false, .colour = colour_of(m)};
  const auto& c = m["cpr"].value("series", nlohmann::json());
  if (!c.contains(key) || !c.contains("time_s")) return s;
  const auto& t = c["time_s"], & v = c[key];
  for (std::size_t i = 0; i < std::min(t.size(), v.size()); ++i)
    if (t[i].is_number() && v[i].is_number()) s.x.push_back(t[i].get<double>()), s.y.push_back(v[i].get<double>());
  return s;
}

// CPR (thesis chapter 5, docs/cpr.md): per run the compression's extremes, the curves over the
// compression like Fig. 5-6 to 5-15, and the cpr-study stage's answers to the thesis's comparisons.
std::string cpr_section(const std::vector<nlohmann::json>& metrics, const nlohmann::json* study, Charts& charts) {
  std::vector<const nlohmann::json*> runs;
  for (const auto& m : metrics)
    if (is_cpr(m)) runs.push_back(&m);
  if (runs.empty() && !study) return "";
  std::string body = "<h2>CPR</h2>\n<p class=\"note\">One chest compression per run (400 N on the sternum over 0.3 s, then released), its airway schedule "
                     "named in the run. Loading surface: mean dorsal displacement of the surface the force pushes on (the compression depth; at the output times); point a: "
                     "of the mid-sternum, at every step; heart: volume change of its blood and mean blood pressure; into the circuits: "
                     "the blood that left the heart into each Windkessel by the end.</p>\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto* m : runs) {
    const auto& c = (*m)["cpr"]["summary"];
    std::string into;
    const nlohmann::json circuits = c.value("into_circuits_end_mL", nlohmann::json::object());  // kept: items() refers to it
    for (const auto& [name, v] : circuits.items())
      if (v.is_number()) into += fmt::format("{} {:.2f}; ", name, v.get<double>());
    rows.push_back({escape((*m)["name"].get<std::string>()), escape(c.value("schedule", std::string())), fmt_value(num(c, "sternal_load_peak_mm")),
                    fmt_value(num(c, "sternum_peak_mm")),
                    fmt_value(num(c, "heart_volume_min_mL")), fmt_value(num(c, "heart_volume_swing_mL")), fmt_value(num(c, "heart_pressure_max_mmHg")),
                    fmt_value(num(c, "pleural_pressure_min_cmH2O")) + " / " + fmt_value(num(c, "pleural_pressure_max_cmH2O")),
                    fmt_value(num(c, "lung_volume_min_mL"), 1), escape(into), fmt::format("{:.1e}", num(c, "conservation_error_mL").value_or(0))});
  }
  if (!rows.empty())
    body += report::table({"motion", "airway schedule", "loading surface, largest (mm)", "point a, largest (mm)", "heart volume, least (mL)", "heart volume swing (mL)", "heart pressure, largest (mmHg)",
                           "pleural pressure, least / largest (cmH2O)", "lung volume, least (mL)", "into the circuits at the end (mL)", "conservation error (mL)"},
                          rows);
  std::string figs = "<div class=\"figures\">";
  for (const auto& [key, title, unit] : std::vector<std::tuple<const char*, const char*, const char*>>{
           {"sternum_dorsal_mm", "Mid-sternum (point a), dorsal", "mm"}, {"heart_volume_change_ml", "Heart volume change", "mL"},
           {"heart_pressure_mmHg", "Pressure in the heart", "mmHg"}, {"pleural_pressure_cmH2O", "Pleural pressure", "cmH2O"},
           {"lung_volume_change_ml", "Lung volume change", "mL"}}) {
    render::LineChart chart{.title = title, .x_label = "time (s)", .y_label = unit, .series = {}, .width = 540, .height = 380, .integer_x = false, .bars = false};
    for (const auto* m : runs)
      if (auto s = cpr_series(*m, key); !s.x.empty()) chart.series.push_back(s);
    if (!chart.series.empty()) figs += charts.draw(chart, title);
  }
  body += figs + "</div>\n";
  if (study) {
    std::vector<std::vector<std::string>> answers;
    for (const auto& c : study->value("comparisons", nlohmann::json::array())) {
      const std::string result = c.value("result", std::string());
      const std::string mark = result == "as in the thesis" ? "<span class=\"within\">&#10003; " : result == "not as in the thesis" ? "<span class=\"outside\">&#10007; " : "<span>";
      answers.push_back({escape(c.value("claim", std::string())), escape(c.value("source", std::string())), mark + escape(result) + "</span>",
                         escape(c.value("detail", std::string()))});
    }
    body += "<h3>The thesis's comparisons (pneuma-cpr-study)</h3>\n" + report::table({"the thesis finds", "source", "here", "values"}, answers);
  }
  return body;
}

// Where the muscles' work went (solver_log.json's load budget, docs/solve.md): per solve a table
// at its last step and the budget's terms over time, so that a reader sees which tissue takes the
// work that should have moved the lungs.
std::string budget_section(const std::vector<std::pair<std::string, report::RunBudget>>& budgets, Charts& charts) {
  if (budgets.empty()) return "";
  std::string body = "<h2>Where the muscles' work goes (load budget)</h2>\n<p class=\"note\">Cumulative from rest, mJ (N mm): what came in (each muscle group's work, "
                     "each external load's) and where it went (the strain energy stored by each tissue group and in the elastic joints, the work against each "
                     "pressure field); the closure is the time integration's error. The chart draws the terms of 5 % of the work in or more, the rest summed.</p>\n";
  for (const auto& [source, run] : budgets) {
    const auto& last = run.steps.back();
    const std::string heading = run.run.empty() ? source : run.run;
    body += "<h3>" + escape(heading) + fmt::format(" (t = {:g} s)</h3>\n", last.time_s);
    body += report::table({"term", "of", "mJ", "share of the work in"}, report::budget_rows(run));
    render::LineChart chart{.title = "Load budget: " + heading, .x_label = "time (s)", .y_label = "mJ", .series = {}, .width = 900, .height = 480, .integer_x = false, .bars = false};
    int colour = 0;
    const auto add = [&](const std::string& name, const std::function<double(const report::BudgetStep&)>& value, bool dashed) {
      render::ChartSeries s{.name = name, .x = {}, .y = {}, .dashed = dashed, .colour = colour++};
      for (const auto& st : run.steps) s.x.push_back(st.time_s), s.y.push_back(value(st));
      chart.series.push_back(s);
    };
    add("work in (all)", [](const report::BudgetStep& st) { return st.in_mJ; }, false);
    const auto drawn = [&](const report::BudgetEntry& e) { return e.side == "in" || std::abs(e.mJ) >= 0.05 * std::abs(last.in_mJ); };
    for (const auto& e : last.entries) {
      if (!drawn(e)) continue;
      const std::string label = e.side == "in" ? "work of " : e.kind == "stored (strain energy)" ? "stored in " : "against the pressure in ";
      add(label + e.name, [kind = e.kind, name = e.name](const report::BudgetStep& st) { return report::budget_value(st, kind, name); }, e.side == "in");
    }
    add("the rest (each under 5 % of the work in)", [&](const report::BudgetStep& st) {
      double rest = 0;
      for (const auto& e : last.entries)
        if (!drawn(e)) rest += report::budget_value(st, e.kind, e.name);
      return rest;
    }, false);
    add("closure", [](const report::BudgetStep& st) { return st.closure_mJ; }, true);
    body += "<div class=\"figures\">" + charts.draw(chart, "load budget over time") + "</div>\n";
  }
  return body;
}

bool any_frames(const std::vector<nlohmann::json>& metrics, const std::function<bool(const nlohmann::json&)>& has) {
  for (const auto& m : metrics)
    for (const auto& f : m.value("frames", nlohmann::json::array()))
      if (has(f)) return true;
  return false;
}

void run(StageContext& ctx) {
  std::vector<nlohmann::json> metrics;
  std::vector<std::string> names;
  for (const auto& f : ctx.inputs("metrics")) {
    nlohmann::json m = io::read_json_file(f);
    if (!m.contains("pneuma_metrics")) throw InputError(f.string() + ": not a metrics.json of pneuma-measure (no 'pneuma_metrics')");
    std::string name = m.value("name", f.parent_path().filename().string());
    if (std::find(names.begin(), names.end(), name) != names.end()) name += " (" + f.parent_path().filename().string() + ")";
    m["name"] = name;
    m["colour"] = static_cast<int>(metrics.size());
    names.push_back(name);
    metrics.push_back(std::move(m));
  }
  const YamlDocument targets_doc = ctx.has_input("targets") ? YamlDocument::load_file(ctx.input("targets"))
                                                            : YamlDocument::load_string(kValidationTargetsYaml, "(config/validation_targets.yaml)");
  const auto targets = report::read_targets(targets_doc);
  std::vector<std::pair<std::string, nlohmann::json>> registrations;
  if (ctx.has_input("registration"))
    for (const auto& f : ctx.inputs("registration")) registrations.emplace_back(f.parent_path().filename().string(), io::read_json_file(f));

  std::vector<std::pair<std::string, report::RunBudget>> budgets;
  if (ctx.has_input("solver_log"))
    for (const auto& f : ctx.inputs("solver_log")) {
      auto b = report::read_run_budget(io::read_json_file(f), f.string());
      if (!b) throw InputError(f.string() + ": this solver_log.json has no load budget (a solve before stage version 11); rerun the solve");
      budgets.emplace_back(f.parent_path().filename().string(), std::move(*b));
    }

  std::optional<nlohmann::json> cpr_study;
  if (ctx.has_input("cpr_study")) {
    cpr_study = io::read_json_file(ctx.input("cpr_study"));
    if (!cpr_study->contains("comparisons")) throw InputError(ctx.input("cpr_study").string() + ": not a cpr_study.json of pneuma-cpr-study (no 'comparisons')");
  }
  // The breathing sections (ribs, diaphragm) take the motions that are not CPR runs.
  std::vector<nlohmann::json> breathing;
  for (const auto& m : metrics)
    if (!is_cpr(m)) breathing.push_back(m);

  const fs::path out_html = ctx.output("report");
  Charts charts(out_html.parent_path() / (out_html.filename().string() + ".charts"));
  const std::string title = ctx.params()["title"].get<std::string>();
  std::string body = "<h1>" + escape(title) + "</h1>\n";
  body += fmt::format("<p class=\"note\">Pneuma {}. Definitions of every quantity: DESIGN.md, \"Measurement definitions\" (docs/measure.md). "
                      "Targets and their sources: {}.</p>\n",
                      escape(kPneumaVersion), escape(ctx.has_input("targets") ? ctx.input("targets").filename().string() : "config/validation_targets.yaml"));

  // The motions.
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& m : metrics) {
      const auto& peak = m.value("peak", nlohmann::json());
      std::string notes;
      for (const auto& n : m.value("notes", nlohmann::json::array())) notes += escape(n.get<std::string>()) + "<br>";
      rows.push_back({escape(m["name"].get<std::string>()), escape(m.value("source", std::string())), std::to_string(m.value("frames", nlohmann::json::array()).size()),
                      peak.is_object() ? fmt::format("{:g} s{}", peak["time_s"].get<double>(), is_cpr(m) ? " (compression)" : "") : "—", notes});
    }
    body += "<h2>Motions compared</h2>\n" + report::table({"motion", "kind", "frames", "peak (inspiration; of a CPR run, compression)", "notes"}, rows);
  }

  // Checks against the targets: one row a target, one column a motion.
  nlohmann::json checks_json = nlohmann::json::array();
  {
    std::vector<std::string> header = {"quantity", "target", "source"};
    for (const auto& n : names) header.push_back(escape(n));
    if (!registrations.empty()) header.push_back("registration");
    std::vector<std::vector<std::string>> rows;
    for (const auto& t : targets) {
      std::vector<report::Check> checks;
      for (const auto& m : metrics) checks.push_back(report::check_metrics(t, m));
      if (!registrations.empty()) {
        if (t.metric == "registration_error_mm")
          checks.push_back(report::check_registration(t, registrations.front().second, "registration (" + registrations.front().first + ")"));
        else
          checks.push_back(report::Check{.target_id = t.id, .motion = "registration", .value = {}, .detail = {}, .within = {}});
      }
      bool any = false;
      for (const auto& c : checks) any |= c.value.has_value();
      if (!any) continue;  // no motion here has this quantity (e.g. pressures without a lung solve)
      std::vector<std::string> row = {escape(t.quantity), escape(band(t)) + (t.band_note.empty() ? "" : "<br><span class=\"note\">" + escape(t.band_note) + "</span>"),
                                      escape(t.source)};
      for (const auto& c : checks) {
        const std::string mark = !c.within ? "" : (*c.within ? "within" : "outside");
        std::string cell = c.value ? "<span class=\"" + mark + "\">" + fmt_value(c.value) + " " + (*c.within ? "&#10003;" : "&#10007;") + "</span>" : "—";
        if (!c.detail.empty() && c.value) cell += "<br><span class=\"note\">" + escape(c.detail) + "</span>";
        row.push_back(cell);
        if (c.value)
          checks_json.push_back({{"target", t.id}, {"quantity", t.quantity}, {"motion", c.motion}, {"value", *c.value}, {"detail", c.detail},
                                 {"low", t.low ? nlohmann::json(*t.low) : nlohmann::json(nullptr)}, {"high", t.high ? nlohmann::json(*t.high) : nlohmann::json(nullptr)},
                                 {"unit", t.unit}, {"source", t.source}, {"mark", mark}});
      }
      rows.push_back(row);
    }
    body += "<h2>Against the literature</h2>\n<p class=\"note\">Values at each motion's peak (inspiration; of a CPR run, the compression): &#10003; within the target band, &#10007; outside it, — not "
            "measured by that motion. A band is the literature's range, or Pneuma's reading of a single value where its note says so.</p>\n" +
            report::table(header, rows);
  }

  // Rib angles.
  if (any_frames(breathing, [](const nlohmann::json& f) { return f.contains("ribs") && !f["ribs"].empty(); })) {
    std::vector<std::size_t> with_ribs;
    for (std::size_t k = 0; k < breathing.size(); ++k)
      if (breathing[k].value("peak", nlohmann::json()).is_object() && !breathing[k]["peak"].value("ribs", nlohmann::json::array()).empty()) with_ribs.push_back(k);
    std::vector<std::string> header = {"rib", "side"};
    for (std::size_t k : with_ribs) header.push_back(escape(name_of(breathing[k])) + " θ"), header.push_back(escape(name_of(breathing[k])) + " ω");
    std::vector<std::vector<std::string>> rows;
    for (int i = 2; i <= 9; ++i)
      for (const char* side : {"right", "left"}) {
        std::vector<std::string> row = {std::to_string(i), side};
        for (std::size_t k : with_ribs) {
          const auto& peak = breathing[k]["peak"];
          row.push_back(fmt_value(rib_value(peak, side, i, "theta_deg")));
          row.push_back(fmt_value(rib_value(peak, side, i, "omega_deg")));
        }
        rows.push_back(row);
      }
    body += "<h2>Rib rotation at peak inspiration</h2>\n<p class=\"note\">θ bucket-handle (about the dorsal–ventral axis, positive when the lateral part rises), "
            "ω pump-handle (about the left–right axis, positive when the ventral end rises), degrees; from the best-fit rigid motion of each rib.</p>\n";
    body += report::table(header, rows);
    std::string figs = "<div class=\"figures\">";
    for (const auto& [key, label] : std::vector<std::pair<const char*, const char*>>{{"theta_deg", "bucket-handle θ (deg)"}, {"omega_deg", "pump-handle ω (deg)"}, {"rotation_deg", "whole rotation (deg)"}}) {
      render::LineChart c{.title = label, .x_label = "rib (mean of both sides)", .y_label = "deg", .series = {}, .width = 540, .height = 380, .integer_x = true, .bars = true};
      for (std::size_t k = 0; k < breathing.size(); ++k) {
        render::ChartSeries s{.name = name_of(breathing[k]), .x = {}, .y = {}, .dashed = false, .colour = colour_of(breathing[k])};
        const auto& peak = breathing[k].value("peak", nlohmann::json());
        for (int i = 2; i <= 9; ++i)
          if (const auto v = peak.is_object() ? rib_mean_sides(peak, i, key) : std::nullopt) s.x.push_back(i), s.y.push_back(*v);
        if (!s.x.empty()) c.series.push_back(s);
      }
      if (std::string(key) == "rotation_deg") {
        for (const auto& t : targets)
          if (t.metric == "rib_rotation_deg") {
            if (t.low) c.series.push_back(level(fmt::format("target {:g} deg", *t.low), *t.low, 1.6, 9.4));
            if (t.high) c.series.push_back(level(fmt::format("target {:g} deg", *t.high), *t.high, 1.6, 9.4));
          }
      }
      if (!c.series.empty()) figs += charts.draw(c, label);
    }
    body += figs + "</div>\n";
  }

  // Diaphragm.
  const auto [t0, t1] = time_span(breathing);
  if (any_frames(breathing, [](const nlohmann::json& f) { return f.contains("mtddcd_mm") && f["mtddcd_mm"].is_number(); })) {
    body += "<h2>Diaphragm</h2>\n<p class=\"note\">D: craniocaudal displacement (positive caudal) of the upper diaphragm surface on L1 (through the right dome apex, "
            "in the sagittal plane Z), L2 (ventral) and L3 (dorsal); MTDDCD at the apex; sternum: ventral displacement of the mid-sternum.</p>\n";
    std::vector<std::vector<std::string>> rows;
    for (const auto& m : breathing) {
      const auto& p = m.value("peak", nlohmann::json());
      if (!p.is_object()) continue;
      const auto& D = p.value("D_mm", nlohmann::json()), & R = p.value("D_over_D1", nlohmann::json());
      rows.push_back({escape(m["name"].get<std::string>()), fmt_value(num(D, "L1")), fmt_value(num(D, "L2")), fmt_value(num(D, "L3")), fmt_value(num(R, "L2")),
                      fmt_value(num(R, "L3")), fmt_value(num(p, "mtddcd_mm")), fmt_value(num(p, "sternum_ventral_mm")), fmt_value(num(p, "mtddcd_over_sternum_ventral"), 1)});
    }
    body += report::table({"motion", "D L1 (mm)", "D L2", "D L3", "D/D1 L2", "D/D1 L3", "MTDDCD (mm)", "sternum ventral (mm)", "MTDDCD / sternum"}, rows);
    render::LineChart ratio{.title = "D/D1 over the breath", .x_label = "time (s)", .y_label = "D / D1", .series = {}, .width = 540, .height = 380, .integer_x = false, .bars = false};
    render::LineChart dome{.title = "Dome descent (MTDDCD)", .x_label = "time (s)", .y_label = "mm, caudal", .series = {}, .width = 540, .height = 380, .integer_x = false, .bars = false};
    for (std::size_t k = 0; k < breathing.size(); ++k) {
      for (const char* line : {"L2", "L3"}) {
        auto s = series(breathing[k], name_of(breathing[k]) + " " + line, colour_of(breathing[k]), [&](const nlohmann::json& f) { return num(f.value("D_over_D1", nlohmann::json()), line); });
        s.dashed = std::string(line) == "L2";
        if (!s.x.empty()) ratio.series.push_back(s);
      }
      auto s = series(breathing[k], name_of(breathing[k]), colour_of(breathing[k]), [](const nlohmann::json& f) { return num(f, "mtddcd_mm"); });
      if (!s.x.empty()) dome.series.push_back(s);
    }
    std::string figs = "<div class=\"figures\">";
    if (!ratio.series.empty()) figs += charts.draw(ratio, "D/D1 over time");
    if (!dome.series.empty()) figs += charts.draw(dome, "MTDDCD over time");
    body += figs + "</div>\n<p class=\"note\">D/D1: L2 (ventral) dashed, L3 (dorsal) solid; the first frame (no motion) has no ratio.</p>\n";
  }

  // Lungs.
  if (any_frames(breathing, [](const nlohmann::json& f) { return f.contains("lung_volume_change_ml") && f["lung_volume_change_ml"].is_number(); })) {
    body += "<h2>Lungs</h2>\n";
    render::LineChart vol{.title = "Lung volume change", .x_label = "time (s)", .y_label = "mL", .series = {}, .width = 540, .height = 380, .integer_x = false, .bars = false};
    for (std::size_t k = 0; k < breathing.size(); ++k) {
      auto s = series(breathing[k], name_of(breathing[k]), colour_of(breathing[k]), [](const nlohmann::json& f) { return num(f, "lung_volume_change_ml"); });
      if (!s.x.empty()) vol.series.push_back(s);
      auto air = series(breathing[k], name_of(breathing[k]) + ", air in", colour_of(breathing[k]), [](const nlohmann::json& f) { return num(f, "air_in_ml"); });
      air.dashed = true;
      if (!air.x.empty()) vol.series.push_back(air);
    }
    for (const auto& t : targets)
      if (t.metric == "lung_volume_change_ml") {
        if (t.low) vol.series.push_back(level(fmt::format("tidal volume {:g} mL", *t.low), *t.low, t0, t1));
        if (t.high) vol.series.push_back(level(fmt::format("tidal volume {:g} mL", *t.high), *t.high, t0, t1));
      }
    std::string figs = "<div class=\"figures\">" + charts.draw(vol, "lung volume change over time");
    if (any_frames(breathing, [](const nlohmann::json& f) { return num(f, "pleural_pressure_cmH2O").has_value(); })) {
      render::LineChart pr{.title = "Alveolar and pleural pressure", .x_label = "time (s)", .y_label = "cmH2O", .series = {}, .width = 540, .height = 380, .integer_x = false, .bars = false};
      for (std::size_t k = 0; k < breathing.size(); ++k) {
        auto a = series(breathing[k], name_of(breathing[k]) + " alveolar", colour_of(breathing[k]), [](const nlohmann::json& f) { return num(f, "alveolar_pressure_cmH2O"); });
        if (!a.x.empty()) pr.series.push_back(a);
        auto p = series(breathing[k], name_of(breathing[k]) + " pleural", colour_of(breathing[k]) + 1, [](const nlohmann::json& f) { return num(f, "pleural_pressure_cmH2O"); });
        if (!p.x.empty()) pr.series.push_back(p);
      }
      for (const auto& t : targets)
        if (t.metric == "pleural_pressure_cmH2O" || t.metric == "alveolar_pressure_min_cmH2O")
          for (const auto& b : {t.low, t.high})
            if (b) pr.series.push_back(level(fmt::format("{} {:g}", t.metric == "pleural_pressure_cmH2O" ? "pleural" : "alveolar", *b), *b, t0, t1));
      figs += charts.draw(pr, "pressures over time");
    }
    body += figs + "</div>\n<p class=\"note\">The lungs with their pleural layer: element volumes of a simulation, the Jacobian of a field. Dashed: the air that crossed a simulation's airway boundary, and the target band.</p>\n";
  }

  body += budget_section(budgets, charts);
  body += cpr_section(metrics, cpr_study ? &*cpr_study : nullptr, charts);

  // Registration.
  for (const auto& [name, r] : registrations) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& ph : r.value("phases", nlohmann::json::array())) {
      if (!ph.contains("error_lungs")) continue;
      const auto& l = ph["error_lungs"], & w = ph["error_chest_wall"];
      std::string parts;
      if (ph.contains("error_chest_wall_parts"))
        for (const auto& [part, e] : ph["error_chest_wall_parts"].items()) parts += fmt::format("{} {:.2f}; ", part, e["mean_mm"].get<double>());
      rows.push_back({fmt::format("{:02d}", ph["phase"].get<int>()), fmt::format("{:.2f} / {:.2f}", l["mean_mm"].get<double>(), l["p95_mm"].get<double>()),
                      fmt::format("{:.2f}", l["mean_true_displacement_mm"].get<double>()), fmt::format("{:.2f} / {:.2f}", w["mean_mm"].get<double>(), w["p95_mm"].get<double>()),
                      fmt::format("{:.2f}", w["mean_true_displacement_mm"].get<double>()), escape(parts), fmt_value(num(ph, "seconds"), 1)});
    }
    if (rows.empty()) continue;
    body += "<h2>Registration against the ground truth (" + escape(name) + ")</h2>\n<p class=\"note\">" + escape(r.value("method", std::string())) +
            ". Error |u − u<sub>true</sub>| in mm: mean / 95th percentile, beside the mean true motion.</p>\n";
    body += report::table({"phase", "lungs: error", "lungs: motion", "chest wall: error", "chest wall: motion", "chest wall parts (mean error)", "s"}, rows);
  }

  // Landmark pairs.
  for (const auto& m : metrics) {
    if (!m.contains("landmarks")) continue;
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : m["landmarks"]["pairs"])
      rows.push_back({escape(p.value("file", std::string())), std::to_string(p["all"]["count"].get<int>()), fmt::format("{:.2f}", p["all"]["mean_mm"].get<double>()),
                      fmt::format("{:.2f}", p["all"]["sd_mm"].get<double>()), fmt::format("{:.2f}", p["all"]["max_mm"].get<double>()),
                      fmt::format("{:.2f}", p["apical_third"]["mean_mm"].get<double>()), fmt::format("{:.2f}", p["basal_third"]["mean_mm"].get<double>())});
    body += "<h2>Landmark displacement (" + escape(m["name"].get<std::string>()) + ")</h2>\n" +
            report::table({"moved phase", "pairs", "mean (mm)", "SD", "max", "apical third mean", "basal third mean"}, rows);
  }

  // Pictures.
  if (ctx.has_input("pictures")) {
    body += "<h2>Geometry</h2>\n<div class=\"figures\">";
    for (const auto& dir : ctx.inputs("pictures")) {
      std::vector<fs::path> pngs;
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".png") pngs.push_back(e.path());
      std::sort(pngs.begin(), pngs.end());
      for (const auto& png : pngs)
        body += "<figure>" + report::inline_png(read_bytes(png), png.filename().string(), 520) + "<figcaption>" +
                escape(dir.parent_path().filename().string() + "/" + dir.filename().string() + "/" + png.filename().string()) + "</figcaption></figure>";
    }
    body += "</div>\n";
  }

  write_file_atomic(out_html, report::page(title, body));
  if (ctx.has_output("summary")) {
    nlohmann::json summary{{"title", title}, {"pneuma_version", kPneumaVersion}, {"motions", names}, {"checks", checks_json}};
    write_file_atomic(ctx.output("summary"), summary.dump(1) + "\n");
  }
  const auto within = std::count_if(checks_json.begin(), checks_json.end(), [](const nlohmann::json& c) { return c["mark"] == "within"; });
  log::info("{} checks: {} within, {} outside", checks_json.size(), within, static_cast<long>(checks_json.size()) - within);
}

}  // namespace

int main(int argc, char** argv) { return run_stage(report_stage_spec(), argc, argv, run); }
