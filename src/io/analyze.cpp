// What-if sweeps (see analyze.hpp).
#include "io/analyze.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/checked.hpp"
#include "common/error.hpp"
#include "io/explain.hpp"
#include "io/pipeline.hpp"
#include "play/bound_sweep.hpp"
#include "synth/regret.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

std::unique_ptr<RunResult> run(const Scenario& sc, const Deadline& deadline) {
  RunOptions ro;
  ro.verify = false;
  ro.need_explicit_game = false;
  ro.deadline = deadline;
  return run_pipeline(sc, ro);
}

/// The initial value of `sc` solved for `objective` (kInf: no winning strategy).
dd::Value value_of(Scenario sc, synth::Objective objective, const Deadline& deadline) {
  sc.objective = objective;
  return run(sc, deadline)->solution->initial_value();
}

json value_json(dd::Value v) {
  return v == dd::kInf ? json(nullptr) : json(v);
}

}  // namespace

namespace {

/// The scenario the sweeps vary: a regret scenario's objective and its algorithm (fast) have
/// no min-max / coop meaning, so they are replaced by the defaults.
Scenario base_of(const Scenario& scenario) {
  Scenario base = scenario;
  if (base.objective == synth::Objective::regret) base.objective = synth::Objective::minmax;
  if (base.algorithm == Algorithm::fast) base.algorithm.reset();
  return base;
}

/// The scenario's world solved once for min-max with its explicit game kept: the min
/// budget, the game every regret point is solved on, and the arena of the bound sweep.
struct World {
  std::unique_ptr<RunResult> run;
  dd::Value min_budget() const { return run->solution->initial_value(); }
};

World solve_world(const Scenario& base, const Deadline& deadline) {
  Scenario s = base;
  s.objective = synth::Objective::minmax;
  RunOptions ro;
  ro.verify = false;
  ro.need_explicit_game = true;
  ro.deadline = deadline;
  return World{run_pipeline(s, ro)};
}

/// The regret at budget B on the world's game (the explicit fast algorithm, as
/// `solve --objective regret --algorithm fast --budget B` computes it).
dd::Value regret_at(const World& w, std::int64_t budget, const Deadline& deadline) {
  synth::RegretOptions ro;
  ro.budget.budget = budget;
  ro.algorithm = synth::RegretAlgorithm::fast;
  ro.deadline = deadline;
  const RunResult& r = *w.run;
  const auto sol = synth::solve_regret_fast({r.arena, r.dfa, r.dfa_view, r.game}, ro);
  return sol->report().min_budget == dd::kInf ? dd::kInf : sol->report().regret;
}

/// Every K on one game: the world without an intervention counter.
play::BoundSweep bound_sweep(const World& w, const AnalyzeOptions& o) {
  game::Arena free = w.run->arena;
  free.human_bound.reset();
  game::ExploreOptions eo;
  eo.deadline = o.deadline;
  const game::ExplicitGame g = game::explore(free, eo);
  return play::sweep_human_bound(g, w.run->dfa_view, o.max_human_bound, o.deadline);
}

dd::Value goal_value(const Scenario& base, const std::string& goal, const Deadline& deadline) {
  Scenario s = base;
  s.task = goal;
  return value_of(s, synth::Objective::minmax, deadline);
}

void set_bounds(const play::BoundSweep& sw, std::vector<BoundPoint>& out, bool& stable) {
  for (const auto& p : sw.points) out.push_back({p.human_bound, p.min_budget, p.coop_value});
  stable = sw.stable;
}

/// The serial stopping rule of by_budget: B from the min budget up until the regret equals
/// the floor (its value at B_max) at a B ≥ the default budget, then B_max. `regret(B)`
/// gives the regret at one budget.
template <class RegretAt>
std::vector<BudgetPoint> budget_sweep(const AnalysisPlan& p, RegretAt regret) {
  std::vector<BudgetPoint> out;
  const dd::Value floor = regret(p.top_budget);
  for (std::int64_t b = p.min_budget; b < p.top_budget; ++b) {
    out.push_back({b, regret(b)});
    if (out.back().regret == floor && b >= *p.default_budget) break;
  }
  out.push_back({p.top_budget, floor});
  return out;
}

}  // namespace

std::size_t AnalysisPlan::num_points() const {
  const std::size_t budgets =
      min_budget == dd::kInf ? 0 : static_cast<std::size_t>(top_budget - min_budget + 1);
  return 1 + goals.size() + budgets;
}

namespace {

AnalysisPlan plan_of(const Scenario& scenario, const World& w) {
  AnalysisPlan p;
  p.task = scenario.task;
  p.min_budget = w.min_budget();
  if (p.min_budget != dd::kInf) {
    synth::BudgetChoice choice;
    choice.budget = scenario.budget;
    if (!scenario.reg_factor.empty()) choice.factor = synth::parse_reg_factor(scenario.reg_factor);
    p.default_budget = synth::resolve_budget(p.min_budget, choice);
    // The floor is taken as the regret at B_max = max(2 x min budget, default B).
    p.top_budget = std::max<std::int64_t>(2 * p.min_budget, *p.default_budget);
  }
  const std::vector<std::string> parts = top_level_conjuncts(scenario.task);
  if (parts.size() > 1) p.goals = parts;
  return p;
}

}  // namespace

AnalysisPlan plan_analysis(const Scenario& scenario, const AnalyzeOptions& o) {
  return plan_of(scenario, solve_world(base_of(scenario), o.deadline));
}

Analysis analyze(const Scenario& scenario, const AnalyzeOptions& o) {
  Analysis a;
  const Scenario base = base_of(scenario);
  const World w = solve_world(base, o.deadline);
  set_bounds(bound_sweep(w, o), a.by_human_bound, a.bound_stable);
  const AnalysisPlan p = plan_of(scenario, w);
  a.min_budget = p.min_budget;
  a.default_budget = p.default_budget;
  if (p.min_budget != dd::kInf)
    a.by_budget = budget_sweep(p, [&](std::int64_t b) { return regret_at(w, b, o.deadline); });
  for (const auto& g : p.goals) a.by_goal.push_back({g, goal_value(base, g, o.deadline)});
  a.by_goal.push_back({scenario.task, a.min_budget});
  return a;
}

AnalysisShard analyze_shard(const Scenario& scenario, std::uint32_t index, std::uint32_t count,
                            const AnalyzeOptions& o) {
  if (count == 0 || index >= count)
    throw Error(ErrorKind::usage, "--shard " + std::to_string(index) + "/" + std::to_string(count) +
                                      ": expected I/N with 0 <= I < N");
  AnalysisShard sh;
  sh.index = index;
  sh.count = count;
  const Scenario base = base_of(scenario);
  const World w = solve_world(base, o.deadline);
  sh.plan = plan_of(scenario, w);
  const std::size_t n = sh.plan.num_points();
  for (std::size_t point = index; point < n; point += count) {
    if (point == 0) {
      sh.has_bounds = true;
      set_bounds(bound_sweep(w, o), sh.by_human_bound, sh.bound_stable);
    } else if (point <= sh.plan.goals.size()) {
      const std::string& g = sh.plan.goals[point - 1];
      sh.goals.push_back({point - 1, {g, goal_value(base, g, o.deadline)}});
    } else {
      const std::int64_t b =
          sh.plan.min_budget + static_cast<std::int64_t>(point - 1 - sh.plan.goals.size());
      sh.budgets.push_back({b, regret_at(w, b, o.deadline)});
    }
  }
  return sh;
}

namespace {

json plan_json(const AnalysisPlan& p) {
  return {{"task", p.task},
          {"min_budget", value_json(p.min_budget)},
          {"default_budget", p.default_budget ? json(*p.default_budget) : json(nullptr)},
          {"top_budget", p.top_budget},
          {"goals", p.goals}};
}

json bound_points_json(const std::vector<BoundPoint>& points) {
  json k = json::array();
  for (const auto& p : points)
    k.push_back({{"human_bound", p.human_bound},
                 {"min_budget", value_json(p.min_budget)},
                 {"coop_value", value_json(p.coop_value)}});
  return k;
}

/// Reads `j[key]` as T, or Error(input) naming the source and the key.
template <class T>
T field(const json& j, const char* key, const std::string& source) {
  try {
    if (!j.is_object() || !j.contains(key)) throw std::invalid_argument("missing");
    return j.at(key).get<T>();
  } catch (const std::exception&) {
    throw Error(ErrorKind::input, source + ": analysis shard: key \"" + std::string(key) +
                                      "\" is missing or has the wrong type");
  }
}

dd::Value value_field(const json& j, const char* key, const std::string& source) {
  if (j.is_object() && j.contains(key) && j.at(key).is_null()) return dd::kInf;
  return field<dd::Value>(j, key, source);
}

}  // namespace

json shard_json(const AnalysisShard& sh) {
  json goals = json::array(), budgets = json::array();
  for (const auto& [i, g] : sh.goals)
    goals.push_back({{"index", i}, {"goal", g.goal}, {"min_budget", value_json(g.min_budget)}});
  for (const auto& b : sh.budgets)
    budgets.push_back({{"budget", b.budget}, {"regret", value_json(b.regret)}});
  json j = {
      {"format", "quasar-analysis-shard/1"}, {"shard", sh.index},    {"shards", sh.count},
      {"plan", plan_json(sh.plan)},          {"goal_points", goals}, {"budget_points", budgets}};
  if (sh.has_bounds) {
    j["by_human_bound"] = bound_points_json(sh.by_human_bound);
    j["human_bound_stable"] = sh.bound_stable;
  }
  return j;
}

AnalysisShard shard_from_json(const json& j, const std::string& source) {
  if (!j.is_object() || field<std::string>(j, "format", source) != "quasar-analysis-shard/1")
    throw Error(ErrorKind::input,
                source +
                    ": not an analysis shard (expected \"format\": "
                    "\"quasar-analysis-shard/1\", written by `quasar analyze --shard`)");
  AnalysisShard sh;
  sh.index = field<std::uint32_t>(j, "shard", source);
  sh.count = field<std::uint32_t>(j, "shards", source);
  if (sh.count == 0 || sh.index >= sh.count)
    throw Error(ErrorKind::input, source + ": analysis shard: \"shard\" must be below \"shards\"");
  const json plan = field<json>(j, "plan", source);
  sh.plan.task = field<std::string>(plan, "task", source);
  sh.plan.min_budget = value_field(plan, "min_budget", source);
  if (!plan.contains("default_budget") || !plan["default_budget"].is_null())
    sh.plan.default_budget = field<std::int64_t>(plan, "default_budget", source);
  sh.plan.top_budget = field<std::int64_t>(plan, "top_budget", source);
  sh.plan.goals = field<std::vector<std::string>>(plan, "goals", source);
  for (const json& g : field<json>(j, "goal_points", source)) {
    const auto i = field<std::size_t>(g, "index", source);
    if (i >= sh.plan.goals.size())
      throw Error(ErrorKind::input, source + ": analysis shard: goal index out of range");
    sh.goals.push_back({i, {sh.plan.goals[i], value_field(g, "min_budget", source)}});
  }
  for (const json& b : field<json>(j, "budget_points", source))
    sh.budgets.push_back(
        {field<std::int64_t>(b, "budget", source), value_field(b, "regret", source)});
  if (j.contains("by_human_bound")) {
    sh.has_bounds = true;
    for (const json& p : field<json>(j, "by_human_bound", source))
      sh.by_human_bound.push_back({field<std::uint32_t>(p, "human_bound", source),
                                   value_field(p, "min_budget", source),
                                   value_field(p, "coop_value", source)});
    sh.bound_stable = field<bool>(j, "human_bound_stable", source);
  }
  return sh;
}

Analysis merge_shards(const std::vector<AnalysisShard>& shards,
                      const std::vector<std::string>& sources) {
  if (shards.empty()) throw Error(ErrorKind::usage, "--merge: no shard files given");
  const AnalysisShard& first = shards.front();
  std::vector<const std::string*> seen(first.count, nullptr);
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const AnalysisShard& sh = shards[s];
    if (sh.count != first.count || plan_json(sh.plan) != plan_json(first.plan))
      throw Error(ErrorKind::input, sources[s] + ": analysis shard of another run than " +
                                        sources[0] + " (its plan or shard count differs)");
    if (seen[sh.index])
      throw Error(ErrorKind::input, sources[s] + ": shard " + std::to_string(sh.index) + "/" +
                                        std::to_string(sh.count) + " is also in " +
                                        *seen[sh.index]);
    seen[sh.index] = &sources[s];
  }
  for (std::uint32_t i = 0; i < first.count; ++i)
    if (!seen[i])
      throw Error(ErrorKind::input, "--merge: shard " + std::to_string(i) + "/" +
                                        std::to_string(first.count) + " is missing");
  const AnalysisPlan& p = first.plan;
  Analysis a;
  a.min_budget = p.min_budget;
  a.default_budget = p.default_budget;
  std::vector<std::optional<dd::Value>> regret(
      p.min_budget == dd::kInf ? 0 : static_cast<std::size_t>(p.top_budget - p.min_budget + 1));
  std::vector<std::optional<dd::Value>> goal(p.goals.size());
  for (const AnalysisShard& sh : shards) {
    if (sh.has_bounds) {
      a.by_human_bound = sh.by_human_bound;
      a.bound_stable = sh.bound_stable;
    }
    for (const auto& [i, g] : sh.goals) goal[i] = g.min_budget;
    for (const auto& b : sh.budgets) {
      if (p.min_budget == dd::kInf || b.budget < p.min_budget || b.budget > p.top_budget)
        throw Error(ErrorKind::input, "--merge: a shard holds budget " + std::to_string(b.budget) +
                                          " outside its plan");
      regret[static_cast<std::size_t>(b.budget - p.min_budget)] = b.regret;
    }
  }
  // Every point is now known once (each shard computed exactly its own indices).
  if (p.min_budget != dd::kInf)
    a.by_budget = budget_sweep(p, [&](std::int64_t b) {
      const auto& v = regret[static_cast<std::size_t>(b - p.min_budget)];
      if (!v) throw Error(ErrorKind::input, "--merge: budget " + std::to_string(b) + " is missing");
      return *v;
    });
  for (std::size_t i = 0; i < p.goals.size(); ++i) {
    if (!goal[i]) throw Error(ErrorKind::input, "--merge: goal " + p.goals[i] + " is missing");
    a.by_goal.push_back({p.goals[i], *goal[i]});
  }
  a.by_goal.push_back({p.task, a.min_budget});
  return a;
}

json analysis_json(const Analysis& a) {
  json k = bound_points_json(a.by_human_bound), b = json::array(), g = json::array();
  for (const auto& p : a.by_budget)
    b.push_back({{"budget", p.budget}, {"regret", value_json(p.regret)}});
  for (const auto& p : a.by_goal)
    g.push_back({{"goal", p.goal}, {"min_budget", value_json(p.min_budget)}});
  return {{"by_human_bound", k},
          {"by_budget", b},
          {"by_goal", g},
          {"min_budget", value_json(a.min_budget)},
          {"human_bound_stable", a.bound_stable},
          {"default_budget", a.default_budget ? json(*a.default_budget) : json(nullptr)}};
}

std::string format_analysis(const Analysis& a) {
  std::ostringstream os;
  os << "by human bound K:\n  " << std::left << std::setw(6) << "K" << std::setw(12) << "min budget"
     << "coop value\n";
  for (const auto& p : a.by_human_bound)
    os << "  " << std::setw(6) << p.human_bound << std::setw(12) << value_text(p.min_budget)
       << value_text(p.coop_value) << "\n";
  if (a.bound_stable) os << "  (the same for every larger K: the values stopped changing)\n";
  os << "by budget B (regret strategy):\n";
  if (a.by_budget.empty())
    os << "  none (no winning strategy, so no budget)\n";
  else
    os << "  " << std::setw(8) << "B"
       << "regret\n";
  for (const auto& p : a.by_budget)
    os << "  " << std::setw(8) << p.budget << value_text(p.regret)
       << (a.default_budget && p.budget == *a.default_budget ? "   <- the default budget" : "")
       << "\n";
  os << "by goal (min budget):\n";
  for (std::size_t i = 0; i < a.by_goal.size(); ++i)
    os << "  " << std::setw(12) << value_text(a.by_goal[i].min_budget)
       << (i + 1 == a.by_goal.size() ? "the whole task: " : "") << a.by_goal[i].goal << "\n";
  return os.str();
}

}  // namespace quasar::io
