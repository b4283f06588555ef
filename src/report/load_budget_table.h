#pragma once
// The load budget of a solve (solver_log.json's steps[].budget, docs/solve.md "Outputs") read for
// the report: where the muscles' work went, at each step. No rendering here: the report stage
// turns these into its table and chart.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pneuma::report {

// One entry of the budget: its side ("in": muscles' and loads' work; "out": stored energy and
// the work against pressure fields), what it is and of what, and its value (mJ, cumulative from rest).
struct BudgetEntry {
  std::string side, kind, name;
  double mJ = 0;
};

struct BudgetStep {
  double time_s = 0;
  std::vector<BudgetEntry> entries;
  double in_mJ = 0, out_mJ = 0, closure_mJ = 0;
};

struct RunBudget {
  std::string run;  // the log's scenario name
  std::vector<BudgetStep> steps;
};

// nullopt when the log carries no budget (a solve before its budget existed); throws InputError
// naming `source` and the step when a budget entry is not a number.
std::optional<RunBudget> read_run_budget(const nlohmann::json& log, const std::string& source);

// The entry of one kind and name at a step, or 0.
double budget_value(const BudgetStep& step, const std::string& kind, const std::string& name);

// The rows of the report's table at the run's last step: one per entry, largest first within
// each kind, with its share of the work that came in.
std::vector<std::vector<std::string>> budget_rows(const RunBudget& run);

}  // namespace pneuma::report
