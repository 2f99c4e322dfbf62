// What-if sweeps (see analyze.hpp).
#include "io/analyze.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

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

dd::Value regret_at(Scenario sc, std::int64_t budget, const Deadline& deadline) {
  sc.objective = synth::Objective::regret;
  sc.engine = synth::Engine::explicit_state;
  sc.algorithm = Algorithm::fast;
  sc.budget = budget;
  sc.reg_factor.clear();
  const auto r = run(sc, deadline);
  return r->regret->report().min_budget == dd::kInf ? dd::kInf : r->regret->report().regret;
}

json value_json(dd::Value v) {
  return v == dd::kInf ? json(nullptr) : json(v);
}

std::string text(dd::Value v) {
  return v == dd::kInf ? "inf" : std::to_string(v);
}

}  // namespace

Analysis analyze(const Scenario& scenario, const AnalyzeOptions& o) {
  Analysis a;
  Scenario base = scenario;
  if (base.objective == synth::Objective::regret) base.objective = synth::Objective::minmax;
  // A regret scenario's algorithm (fast) has no min-max / coop meaning: use the default.
  if (base.algorithm == Algorithm::fast) base.algorithm.reset();
  {
    // Every K on one game: the scenario's world without an intervention counter (the
    // pipeline with K = 0 gives the arena and the DFA; any turn model accepts K = 0).
    Scenario s = base;
    s.human_bound = 0;
    s.objective = synth::Objective::minmax;
    RunOptions ro;
    ro.verify = false;
    ro.need_explicit_game = true;
    ro.deadline = o.deadline;
    const auto r = run_pipeline(s, ro);
    game::Arena free = r->arena;
    free.human_bound.reset();
    game::ExploreOptions eo;
    eo.deadline = o.deadline;
    const game::ExplicitGame g = game::explore(free, eo);
    const play::BoundSweep sw =
        play::sweep_human_bound(g, r->dfa_view, o.max_human_bound, o.deadline);
    for (const auto& p : sw.points)
      a.by_human_bound.push_back({p.human_bound, p.min_budget, p.coop_value});
    a.bound_stable = sw.stable;
  }
  a.min_budget = value_of(base, synth::Objective::minmax, o.deadline);
  if (a.min_budget != dd::kInf) {
    synth::BudgetChoice choice;
    choice.budget = scenario.budget;
    if (!scenario.reg_factor.empty()) choice.factor = synth::parse_reg_factor(scenario.reg_factor);
    a.default_budget = synth::resolve_budget(a.min_budget, choice);
    // The floor is taken as the regret at B_max = max(2 x min budget, default B); the sweep
    // walks up from the min budget and stops once it is there (past the default budget),
    // then shows B_max itself.
    const std::int64_t top = std::max<std::int64_t>(2 * a.min_budget, *a.default_budget);
    const dd::Value floor = regret_at(base, top, o.deadline);
    for (std::int64_t b = a.min_budget; b < top; ++b) {
      a.by_budget.push_back({b, regret_at(base, b, o.deadline)});
      if (a.by_budget.back().regret == floor && b >= *a.default_budget) break;
    }
    a.by_budget.push_back({top, floor});
  }
  const std::vector<std::string> parts = top_level_conjuncts(scenario.task);
  if (parts.size() > 1)
    for (const auto& g : parts) {
      Scenario s = base;
      s.task = g;
      a.by_goal.push_back({g, value_of(s, synth::Objective::minmax, o.deadline)});
    }
  a.by_goal.push_back({scenario.task, a.min_budget});
  return a;
}

json analysis_json(const Analysis& a) {
  json k = json::array(), b = json::array(), g = json::array();
  for (const auto& p : a.by_human_bound)
    k.push_back({{"human_bound", p.human_bound},
                 {"min_budget", value_json(p.min_budget)},
                 {"coop_value", value_json(p.coop_value)}});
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
    os << "  " << std::setw(6) << p.human_bound << std::setw(12) << text(p.min_budget)
       << text(p.coop_value) << "\n";
  if (a.bound_stable) os << "  (the same for every larger K: the values stopped changing)\n";
  os << "by budget B (regret strategy):\n";
  if (a.by_budget.empty())
    os << "  none (no winning strategy, so no budget)\n";
  else
    os << "  " << std::setw(8) << "B"
       << "regret\n";
  for (const auto& p : a.by_budget)
    os << "  " << std::setw(8) << p.budget << text(p.regret)
       << (a.default_budget && p.budget == *a.default_budget ? "   <- the default budget" : "")
       << "\n";
  os << "by goal (min budget):\n";
  for (std::size_t i = 0; i < a.by_goal.size(); ++i)
    os << "  " << std::setw(12) << text(a.by_goal[i].min_budget)
       << (i + 1 == a.by_goal.size() ? "the whole task: " : "") << a.by_goal[i].goal << "\n";
  return os.str();
}

}  // namespace quasar::io
