// Explanations of lost games (see explain.hpp).
#include "io/explain.hpp"

#include <sstream>

#include "common/error.hpp"
#include "io/play_record.hpp"
#include "io/report.hpp"
#include "io/strategy_writer.hpp"
#include "ltlf/formula.hpp"
#include "ltlf/parser.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

std::vector<std::string> conjuncts_of(ltlf::FormulaStore& store, ltlf::Formula f) {
  std::vector<std::string> out;
  if (store.kind(f) != ltlf::Kind::and_) return {store.to_string(f)};
  for (ltlf::Formula c : store.children(f)) out.push_back(store.to_string(c));
  return out;
}

/// The conjuncts the human can block: dropping one (keeping the others) makes the task
/// winnable. A task that is no conjunction has none to drop.
std::vector<std::string> blockable_conjuncts(const Scenario& sc, const Deadline& deadline) {
  ltlf::FormulaStore store;
  ltlf::ParseOptions po;
  po.source_name = "<task>";
  const ltlf::Formula f = ltlf::parse(store, sc.task, po);
  std::vector<std::string> out;
  if (store.kind(f) != ltlf::Kind::and_) return out;
  const auto& kids = store.children(f);
  for (std::size_t i = 0; i < kids.size(); ++i) {
    std::vector<ltlf::Formula> rest;
    for (std::size_t j = 0; j < kids.size(); ++j)
      if (j != i) rest.push_back(kids[j]);
    Scenario s = sc;
    s.task = store.to_string(store.and_(rest));
    // Winnable = the robot can force the task (regret has no budget otherwise).
    if (s.objective == synth::Objective::regret) s.objective = synth::Objective::minmax;
    RunOptions ro;
    ro.verify = false;
    ro.need_explicit_game = false;
    ro.deadline = deadline;
    if (run_pipeline(s, ro)->winning()) out.push_back(store.to_string(kids[i]));
  }
  return out;
}

json position_json(const RunResult& r, const play::PlayState& p, bool dead) {
  json j{{"state", play::format_state(r.arena, *r.game, p.game_state)},
         {"atoms", atoms_json(r.arena, *r.game, p.game_state)},
         {"dfa", p.dfa_state},
         {"dead", dead}};
  if (r.game->num_vars > r.arena.task.variables.size())
    j["k"] = r.game->values(p.game_state).back();
  return j;
}

json bound_json(const play::BoundAnswer& b) {
  switch (b.kind) {
    case play::BoundAnswer::Kind::none:
      return nullptr;
    case play::BoundAnswer::Kind::every:
      return "every";
    case play::BoundAnswer::Kind::finite:
      break;
  }
  return b.k;
}

}  // namespace

std::vector<std::string> top_level_conjuncts(const std::string& formula) {
  ltlf::FormulaStore store;
  ltlf::ParseOptions po;
  po.source_name = "<task>";
  return conjuncts_of(store, ltlf::parse(store, formula, po));
}

Explanation explain_lost_game(RunResult& r, const ExplainOptions& o) {
  game::ExploreOptions eo;
  eo.deadline = o.deadline;
  if (!r.game) r.game = std::make_shared<game::ExplicitGame>(game::explore(r.arena, eo));
  Explanation e;
  e.witness = play::explain_witness(*r.game, r.dfa_view, o.max_steps, o.deadline);
  // The bound question is asked of the game without a counter.
  if (r.arena.human_bound) {
    game::Arena free = r.arena;
    free.human_bound.reset();
    const game::ExplicitGame g = game::explore(free, eo);
    e.bound = play::largest_realizable_bound(g, r.dfa_view, r.arena.human_bound, o.deadline);
  } else {
    e.bound = play::largest_realizable_bound(*r.game, r.dfa_view, std::nullopt, o.deadline);
  }
  if (o.conjuncts) e.blockable = blockable_conjuncts(r.scenario, o.deadline);
  return e;
}

json explanation_json(const RunResult& r, const Explanation& e) {
  const play::Witness& w = e.witness;
  json steps = json::array();
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    const auto& s = w.steps[i];
    steps.push_back({{"step", i + 1},
                     {"robot", play::format_op(r.arena, s.robot_op)},
                     {"cost", s.cost},
                     {"human", play::format_op(r.arena, s.human_op)},
                     {"matters", s.matters},
                     {"after", position_json(r, s.after, s.dead_after)}});
  }
  json witness{
      {"initial", position_json(r, w.initial, w.initial_dead)}, {"steps", steps}, {"end", w.end}};
  if (w.end == "loop") witness["loop_to"] = w.loop_to;
  return {{"dead_step", w.dead_step ? json(*w.dead_step) : json(nullptr)},
          {"moves_that_matter", w.moves_that_matter},
          {"largest_realizable_bound", bound_json(e.bound)},
          {"blockable_conjuncts", e.blockable ? json(*e.blockable) : json(nullptr)},
          {"witness", witness}};
}

json witness_play_json(const RunResult& r, const Explanation& e) {
  const play::Witness& w = e.witness;
  play::Play p;
  p.objective = synth::Objective::minmax;
  p.initial = {w.initial.game_state, w.initial.dfa_state, {}};  // min-max: no memory
  std::int64_t total = 0;
  for (const auto& s : w.steps) {
    play::Step st;
    st.before = {s.before.game_state, s.before.dfa_state, {}};
    st.robot_op = s.robot_op;
    st.cost = s.cost;
    st.human_op = s.human_op;
    st.after = {s.after.game_state, s.after.dfa_state, {}};
    total += s.cost;
    st.cost_so_far = total;
    p.steps.push_back(st);
  }
  p.end = w.end == "dead"   ? "the task is dead after step " + std::to_string(*w.dead_step)
          : w.end == "loop" ? "the human repeats a loop back to step " + std::to_string(w.loop_to)
                            : "shown up to " + std::to_string(w.steps.size()) + " steps";
  json j = play_json(r, p);
  j["initial"]["dead"] = w.initial_dead;
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    j["steps"][i]["matters"] = w.steps[i].matters;
    j["steps"][i]["after"]["dead"] = w.steps[i].dead_after;
  }
  j["explanation"] = explanation_json(r, e);
  return j;
}

json counter_strategy_file_json(const RunResult& r, const play::CounterStrategy& strategy,
                                const Explanation& e) {
  json j = counter_strategy_json(r.arena, *r.game, strategy);
  j["format"] = kCounterStrategyFormat;
  j["explanation"] = explanation_json(r, e);
  j["witness_play"] = witness_play_json(r, e);
  return j;
}

bool is_counter_strategy_json(const json& j) {
  return j.is_object() && j.value("format", std::string()) == kCounterStrategyFormat &&
         j.contains("witness_play") && j["witness_play"].is_object();
}

std::string format_explanation(const RunResult& r, const Explanation& e) {
  const play::Witness& w = e.witness;
  std::ostringstream os;
  os << "witness (the robot follows its cheapest plan for a passing human; the human moves only "
        "when passing would let the robot win):\n"
     << play::format_witness(r.arena, *r.game, w);
  os << "dead step:        ";
  if (w.dead_step)
    os << *w.dead_step
       << (*w.dead_step == 0 ? " (the robot cannot finish alone from the start)" : "") << "\n";
  else
    os << "none (the task stays possible; the human wins by repeating a loop)\n";
  os << "moves that matter: ";
  if (w.moves_that_matter.empty()) os << "none";
  for (std::size_t i = 0; i < w.moves_that_matter.size(); ++i)
    os << (i ? ", " : "") << "step " << w.moves_that_matter[i];
  os << "\nlargest human bound K the robot wins: ";
  switch (e.bound.kind) {
    case play::BoundAnswer::Kind::none:
      os << "none (not even K = 0: the robot cannot finish alone)\n";
      break;
    case play::BoundAnswer::Kind::every:
      os << "every finite K (only the unbounded human wins, by a loop; `quasar analyze` gives "
            "the min budget per K)\n";
      break;
    case play::BoundAnswer::Kind::finite:
      os << e.bound.k << " (--human-bound " << e.bound.k << " is winnable, " << e.bound.k + 1
         << " is not)\n";
      break;
  }
  os << "blockable conjuncts: ";
  if (!e.blockable) {
    os << "not computed (--explain re-solves the task without each conjunct)\n";
  } else if (e.blockable->empty()) {
    os << "none (the task has no top-level conjunct whose removal makes it winnable)\n";
  } else {
    for (std::size_t i = 0; i < e.blockable->size(); ++i)
      os << (i ? "; " : "") << (*e.blockable)[i];
    os << " (without it the task is winnable)\n";
  }
  return os.str();
}

}  // namespace quasar::io
