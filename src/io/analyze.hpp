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
#include <utility>
#include <vector>

#include "common/limits.hpp"
#include "dd/dd.hpp"
#include "io/scenario.hpp"

namespace quasar::io {

struct AnalyzeOptions {
  std::uint32_t max_human_bound = 10;  ///< K = 0 … this (fewer when a K is lost)
  Deadline deadline;
  unsigned threads = 1;  ///< sweep points solved at once (results as with one)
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

/// The independent points of an analysis, for running it as shards (`quasar analyze --shard
/// I/N`, one process or machine each, merged afterwards). Point 0 is the whole human-bound
/// sweep (one game), then one point per top-level conjunct (when there are several), then
/// one per budget from the min budget to B_max (every budget: a shard cannot know where
/// the serial sweep would stop; the merge applies the serial stopping rule).
struct AnalysisPlan {
  std::string task;
  dd::Value min_budget = dd::kInf;
  std::optional<std::int64_t> default_budget;
  std::int64_t top_budget = 0;     ///< B_max (meaningful when min_budget is finite)
  std::vector<std::string> goals;  ///< the top-level conjuncts; empty for a single goal
  std::size_t num_points() const;
};

/// One shard's share of the points: those whose index is ≡ index (mod count).
struct AnalysisShard {
  std::uint32_t index = 0, count = 1;
  AnalysisPlan plan;
  bool has_bounds = false;  ///< this shard holds point 0
  std::vector<BoundPoint> by_human_bound;
  bool bound_stable = false;
  std::vector<std::pair<std::size_t, GoalPoint>> goals;  ///< (conjunct index, point)
  std::vector<BudgetPoint> budgets;
};

/// The plan (one min-max solve of the scenario). Every shard computes it, so shards need
/// nothing from each other.
AnalysisPlan plan_analysis(const Scenario& scenario, const AnalyzeOptions& options = {});

/// Computes shard `index` of `count` (0 ≤ index < count; Error(usage) otherwise).
AnalysisShard analyze_shard(const Scenario& scenario, std::uint32_t index, std::uint32_t count,
                            const AnalyzeOptions& options = {});

/// A shard as the JSON object `quasar-analysis-shard/1` (docs/formats.md), and back;
/// shard_from_json names `source` in its errors (Error(input)).
nlohmann::json shard_json(const AnalysisShard& shard);
AnalysisShard shard_from_json(const nlohmann::json& j, const std::string& source);

/// The analysis the serial run gives, from all `count` shards of one plan (each once, in any
/// order; `sources` names them in errors, parallel to `shards`). Error(input) for a missing,
/// repeated or foreign shard.
Analysis merge_shards(const std::vector<AnalysisShard>& shards,
                      const std::vector<std::string>& sources);

/// {"by_human_bound": [{"human_bound", "min_budget", "coop_value"}], "by_budget":
/// [{"budget", "regret"}], "by_goal": [{"goal", "min_budget"}], "min_budget",
/// "human_bound_stable", "default_budget"}; infinite values are null.
nlohmann::json analysis_json(const Analysis& a);

/// Three small tables for a terminal.
std::string format_analysis(const Analysis& a);

/// A self-contained HTML page of the same tables with a line plot per sweep (static: inline
/// SVG, no script); `title` is HTML-escaped.
std::string analysis_html(const Analysis& a, const std::string& title);

}  // namespace quasar::io
