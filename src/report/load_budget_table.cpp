#include "report/load_budget_table.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "report/html.h"

namespace pneuma::report {

namespace {

// The budget's groups in the order of the table, with the words the report shows.
struct Group {
  const char* key;
  const char* side;
  const char* kind;
};
constexpr Group kGroups[] = {
    {"muscle_work_mJ", "in", "muscle group's work"},
    {"load_work_mJ", "in", "external load's work"},
    {"strain_energy_mJ", "out", "stored (strain energy)"},
    {"pressure_work_mJ", "out", "work against a pressure field"},
};

double number(const nlohmann::json& j, const std::string& what, const std::string& source, std::size_t step) {
  if (!j.is_number()) throw InputError(fmt::format("{}: steps[{}].budget.{} is not a number", source, step, what));
  return j.get<double>();
}

}  // namespace

std::optional<RunBudget> read_run_budget(const nlohmann::json& log, const std::string& source) {
  if (!log.is_object() || !log.contains("steps") || !log["steps"].is_array()) throw InputError(source + ": not a solver_log.json of pneuma-solve (no 'steps')");
  RunBudget run;
  run.run = log.value("scenario", std::string());
  const auto& steps = log["steps"];
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto& s = steps[i];
    if (!s.contains("budget")) continue;
    const auto& b = s["budget"];
    BudgetStep step;
    step.time_s = number(s.value("time_s", nlohmann::json()), "time_s", source, i);
    for (const auto& g : kGroups) {
      if (!b.contains(g.key)) continue;
      for (const auto& [name, v] : b[g.key].items()) step.entries.push_back({g.side, g.kind, name, number(v, std::string(g.key) + "." + name, source, i)});
    }
    step.in_mJ = number(b.value("in_mJ", nlohmann::json()), "in_mJ", source, i);
    step.out_mJ = number(b.value("out_mJ", nlohmann::json()), "out_mJ", source, i);
    step.closure_mJ = number(b.value("closure_mJ", nlohmann::json()), "closure_mJ", source, i);
    run.steps.push_back(std::move(step));
  }
  if (run.steps.empty()) return std::nullopt;
  return run;
}

double budget_value(const BudgetStep& step, const std::string& kind, const std::string& name) {
  for (const auto& e : step.entries)
    if (e.kind == kind && e.name == name) return e.mJ;
  return 0;
}

std::vector<std::vector<std::string>> budget_rows(const RunBudget& run) {
  std::vector<std::vector<std::string>> rows;
  if (run.steps.empty()) return rows;
  const BudgetStep& last = run.steps.back();
  const double in = last.in_mJ;
  const auto share = [&](double v) { return std::abs(in) > 0 ? fmt::format("{:.1f} %", 100 * v / in) : std::string("—"); };
  for (const auto& g : kGroups) {
    std::vector<BudgetEntry> of_kind;
    for (const auto& e : last.entries)
      if (e.kind == g.kind) of_kind.push_back(e);
    std::stable_sort(of_kind.begin(), of_kind.end(), [](const BudgetEntry& a, const BudgetEntry& b) { return std::abs(a.mJ) > std::abs(b.mJ); });
    for (const auto& e : of_kind) rows.push_back({escape(e.kind), escape(e.name), fmt::format("{:.2f}", e.mJ), share(e.mJ)});
  }
  rows.push_back({"in (the work done on the body)", "", fmt::format("{:.2f}", last.in_mJ), share(last.in_mJ)});
  rows.push_back({"out (stored and against pressures)", "", fmt::format("{:.2f}", last.out_mJ), share(last.out_mJ)});
  rows.push_back({"closure (in − out: the time integration's error)", "", fmt::format("{:.2f}", last.closure_mJ), share(last.closure_mJ)});
  return rows;
}

}  // namespace pneuma::report
