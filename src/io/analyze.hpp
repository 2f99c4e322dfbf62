// quasar::io analyze — the trade-offs behind a strategy ("what if"): the min budget and the
// cooperative value as functions of the human bound K, the regret as a function of the
// budget B, and the min budget of each top-level conjunct of the task alone. Every K comes
// from one game without an intervention counter (play::sweep_human_bound); each budget and
// goal point is one run_pipeline solve of a modified scenario (the pipeline builds its game
// per run). `quasar analyze` prints it; keys in docs/formats.md.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "dd/dd.hpp"
#include "io/scenario.hpp"

namespace quasar::io {

struct AnalyzeOptions {
  std::uint32_t max_human_bound = 10;  ///< K = 0 … this (fewer when a K is lost)
  Deadline deadline;
};

struct BoundPoint {
  std::uint32_t human_bound = 0;
  dd::Value min_budget = dd::kInf;
  dd::Value coop_value = dd::kInf;
};
struct BudgetPoint {
  std::int64_t budget = 0;
  dd::Value regret = dd::kInf;
};
struct GoalPoint {
  std::string goal;  ///< a top-level conjunct, or the whole task (last)
  dd::Value min_budget = dd::kInf;
};

struct Analysis {
  std::vector<BoundPoint> by_human_bound;
  bool bound_stable = false;        ///< by_human_bound stopped because the values stopped changing
  dd::Value min_budget = dd::kInf;  ///< of the scenario as given (its own bound)
  std::optional<std::int64_t> default_budget;  ///< the B `solve --objective regret` picks
  std::vector<BudgetPoint> by_budget;
  std::vector<GoalPoint> by_goal;
};

/// by_human_bound: K = 0 … max_human_bound, stopping after the first K with no winning
/// strategy (a stronger human cannot do less) or at the first K whose value functions equal
/// those of K − 1 (then every larger K gives the same values). by_budget: B from the
/// scenario's min budget up, until the regret equals its value at B_max = max(2 × min
/// budget, default B) and B ≥ the default B, then B_max; empty when the game is lost.
/// by_goal: each top-level conjunct alone, then the whole task. Regret points use
/// the explicit fast algorithm; the others the scenario's engine.
Analysis analyze(const Scenario& scenario, const AnalyzeOptions& options = {});

/// {"by_human_bound": [{"human_bound", "min_budget", "coop_value"}], "by_budget":
/// [{"budget", "regret"}], "by_goal": [{"goal", "min_budget"}], "min_budget",
/// "human_bound_stable", "default_budget"}; infinite values are null.
nlohmann::json analysis_json(const Analysis& a);

/// Three small tables for a terminal.
std::string format_analysis(const Analysis& a);

}  // namespace quasar::io
