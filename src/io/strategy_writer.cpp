// Strategy writers (see strategy_writer.hpp).
#include "io/strategy_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/checked.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "io/dot_text.hpp"
#include "io/report.hpp"
#include "io/scenario.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

json value_json(dd::Value v) {
  return v == dd::kInf ? json(nullptr) : json(v);
}

json op_json(const game::Arena& arena, const game::GameGraph& gr, std::int64_t choice) {
  if (choice < 0) return nullptr;
  const std::uint32_t op = gr.choice_op[std::size_t(choice)];
  const auto& o = arena.task.operators.at(op);
  return json{{"name", o.name},
              {"args", o.args},
              {"op", op},
              {"cost", gr.choice_cost[std::size_t(choice)]}};
}

json vars_json(const game::Arena& arena, const game::ExplicitGame& game, std::uint32_t s) {
  const auto& vars = arena.task.variables;
  const auto v = game.values(s);
  json assign = json::object();
  for (std::size_t k = 0; k < vars.size() && k < game.num_vars; ++k)
    assign[vars[k].name] = vars[k].values.at(v[k]);
  return assign;
}

// The inside of a DOT string literal (io::dot_string without its quotes).
std::string dot_escape(const std::string& s) {
  const std::string q = dot_string(s);
  return q.substr(1, q.size() - 2);
}

}  // namespace

namespace {

bool is_regret(const synth::Strategy& strategy) {
  return strategy.objective() == synth::Objective::regret;
}

/// The key of a position's value: a regret strategy's value is its regret.
const char* value_key(const synth::Strategy& strategy) {
  return is_regret(strategy) ? "regret" : "value";
}

}  // namespace

json strategy_json(const game::Arena& arena, const game::ExplicitGame& game,
                   const play::Outcome& outcome, const synth::Strategy& strategy) {
  const auto& gr = game.graph;
  const auto& vars = arena.task.variables;
  const std::vector<std::string> memory = strategy.memory_names();
  const char* note = strategy.action_note_name();
  std::vector<json> succ(outcome.nodes.size(), json::array());
  for (const auto& e : outcome.edges)
    succ[e.from].push_back({{"human", play::format_op(arena, e.human_op)}, {"to", e.to}});
  json states = json::array();
  for (std::size_t i = 0; i < outcome.nodes.size(); ++i) {
    const auto& n = outcome.nodes[i];
    const std::uint32_t s = n.position.game_state;
    const auto v = game.values(s);
    json st{{"id", i},
            {"atoms", atoms_json(arena, game, s)},
            {"vars", vars_json(arena, game, s)},
            {"dfa", n.position.dfa_state},
            {"accepting", n.accepting},
            {value_key(strategy), value_json(n.value)},
            {"action", op_json(arena, gr, n.choice)}};
    for (std::size_t w = 0; w < memory.size(); ++w)
      st[memory[w]] = value_json(n.position.memory.word[w]);
    if (note) st[note] = n.choice >= 0 && n.note ? value_json(*n.note) : json(nullptr);
    if (game.num_vars > vars.size()) st["k"] = v[game.num_vars - 1];
    json opt = json::array();
    for (std::uint32_t op : n.allowed) opt.push_back(play::format_op(arena, op));
    st["optimal"] = opt;
    st["successors"] = succ[i];
    states.push_back(std::move(st));
  }
  const json initial = outcome.nodes.empty() ? json(nullptr) : value_json(outcome.nodes[0].value);
  json j{{"format", is_regret(strategy) ? kRegretStrategyFormat : kStrategyFormat},
         {"objective", to_string(strategy.objective())},
         {"tie_break", strategy.tie_break()},
         {"states", states},
         {"truncated", outcome.truncated}};
  if (is_regret(strategy)) {
    j["regret"] = initial;
    j["memory"] = "u = utility (robot cost) so far, b = best alternative so far (null = none)";
  } else {
    j["initial_value"] = initial;
  }
  if (const auto b = strategy.budget()) j["budget"] = value_json(*b);
  if (strategy.permissive()) {
    j["permissive"] = true;
    j["memory"] =
        "cost = cost so far, promise = least open promise (null = none), lock = 1 once "
        "committed to a worst-case optimal play";
  }
  return j;
}

std::string strategy_dot(const game::Arena& arena, const game::ExplicitGame& game,
                         const play::Outcome& outcome, const synth::Strategy& strategy,
                         std::size_t max_nodes) {
  if (outcome.nodes.size() > max_nodes)
    throw Error(ErrorKind::usage, "the strategy has " + std::to_string(outcome.nodes.size()) +
                                      " states; DOT output is limited to " +
                                      std::to_string(max_nodes) + " (--dot-max-states)");
  const std::vector<std::string> memory = strategy.memory_names();
  // The DOT labels keep the regret strategy's short names (u, b, ba) of the papers.
  const std::string note = is_regret(strategy)           ? "ba"
                           : strategy.action_note_name() ? strategy.action_note_name()
                                                         : "";
  std::ostringstream os;
  os << "digraph " << (is_regret(strategy) ? "regret_strategy" : "strategy")
     << " {\n  rankdir=LR;\n  node [shape=box, fontsize=10];\n";
  for (std::size_t i = 0; i < outcome.nodes.size(); ++i) {
    const auto& n = outcome.nodes[i];
    std::string label = play::format_state(arena, game, n.position.game_state) + "\ndfa " +
                        std::to_string(n.position.dfa_state);
    for (std::size_t w = 0; w < memory.size(); ++w)
      label += ", " + memory[w] + " " + value_text(n.position.memory.word[w]);
    label += std::string(", ") + value_key(strategy) + " " + value_text(n.value);
    if (n.choice >= 0) {
      label += "\n" + play::format_op(arena, game.graph.choice_op[std::size_t(n.choice)]);
      if (n.note) label += " (" + note + " " + value_text(*n.note) + ")";
    }
    os << "  n" << i << " [label=\"" << dot_escape(label) << "\""
       << (n.accepting ? ", peripheries=2" : "") << (i == 0 ? ", style=bold" : "") << "];\n";
  }
  for (const auto& e : outcome.edges)
    os << "  n" << e.from << " -> n" << e.to << " [label=\""
       << dot_escape(play::format_op(arena, e.human_op)) << "\"];\n";
  os << "}\n";
  return os.str();
}

nlohmann::json counter_strategy_json(const game::Arena& arena, const game::ExplicitGame& game,
                                     const play::CounterStrategy& cs) {
  json states = json::array();
  for (std::size_t i = 0; i < cs.nodes.size(); ++i) {
    const auto& n = cs.nodes[i];
    json counters = json::array();
    for (const auto& c : n.counters)
      counters.push_back({{"robot", play::format_op(arena, c.robot_op)},
                          {"human", play::format_op(arena, c.human_op)},
                          {"to", c.to}});
    states.push_back({{"id", i},
                      {"state", play::format_state(arena, game, n.state.game_state)},
                      {"dfa", n.state.dfa_state},
                      {"counters", counters}});
  }
  return json{{"player", "human"},
              {"meaning",
               "the human's winning strategy: for every robot action at a state, "
               "the human's answer that keeps the task from being completed"},
              {"states", states},
              {"truncated", cs.truncated}};
}

std::string counter_strategy_dot(const game::Arena& arena, const game::ExplicitGame& game,
                                 const play::CounterStrategy& cs, std::size_t max_nodes) {
  if (cs.nodes.size() > max_nodes)
    throw Error(ErrorKind::usage, "the counter-strategy has " + std::to_string(cs.nodes.size()) +
                                      " states; DOT output is limited to " +
                                      std::to_string(max_nodes) + " (--dot-max-states)");
  std::ostringstream os;
  os << "digraph counter_strategy {\n  rankdir=LR;\n  node [shape=box, fontsize=10];\n";
  for (std::size_t i = 0; i < cs.nodes.size(); ++i) {
    const auto& n = cs.nodes[i];
    const std::string label = play::format_state(arena, game, n.state.game_state) + "\ndfa " +
                              std::to_string(n.state.dfa_state);
    os << "  n" << i << " [label=\"" << dot_escape(label) << "\"" << (i == 0 ? ", style=bold" : "")
       << "];\n";
    for (const auto& c : n.counters)
      os << "  n" << i << " -> n" << c.to << " [label=\""
         << dot_escape("robot " + play::format_op(arena, c.robot_op) + "\nhuman " +
                       play::format_op(arena, c.human_op))
         << "\"];\n";
  }
  os << "}\n";
  return os.str();
}

}  // namespace quasar::io
