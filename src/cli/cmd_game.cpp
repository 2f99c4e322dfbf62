// `quasar game` — build the robot-vs-human game of a domain + problem (and, with --task,
// its product with the task's DFA) and report its size and the time of each phase. All the
// work is in quasar::game; this file only parses flags and prints.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/resources.hpp"
#include "cli/world_options.hpp"
#include "common/bits.hpp"
#include "common/error.hpp"
#include "dd/dd.hpp"
#include "game/explicit_game.hpp"
#include "game/load.hpp"
#include "io/pipeline.hpp"
#include "io/task_dfa.hpp"
#include "ltlf/dfa.hpp"
#include "ltlf/translate.hpp"
#include "pddl/pddl.hpp"

namespace quasar::cli {
namespace {

struct GameArgs {
  WorldArgs world;
  bool json = false;
  LimitArgs limits;
  std::uint64_t max_states = 0;
};

class Stopwatch {
 public:
  double lap() {
    auto now = std::chrono::steady_clock::now();
    double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

int run_game(const GameArgs& a, CLI::App* app) {
  const io::Scenario sc = world_scenario(a.world, *app, TaskUse::optional);
  game::ExploreOptions eo;
  eo.deadline = apply_limits(a.limits, *app);
  eo.max_states = a.max_states;
  const std::string& domain = sc.domain;

  std::map<std::string, double> times;
  Stopwatch sw;
  double total = 0;
  auto phase = [&](const char* name) {
    double t = sw.lap();
    times[name] = t;
    total += t;
  };

  game::Arena arena = io::load_world(sc, eo.deadline);
  const std::vector<std::string> warnings = io::world_warnings(arena);
  print_warnings(warnings);  // on stderr under --json too, as every subcommand does
  phase("translate");
  game::ExplicitGame g = game::explore(arena, eo);
  phase("explore");

  std::optional<game::ProductGame> prod;
  std::uint32_t dfa_states = 0;
  if (!sc.task.empty()) {
    // The same task automaton as `solve`: syntax errors named <task>, a constant atom
    // noted and fixed rather than an error.
    dd::Manager mgr;
    std::vector<std::pair<std::string, bool>> constants;
    const ltlf::Dfa dfa = io::task_dfa(sc, arena, mgr, eo.deadline, constants);
    for (const auto& [atom, v] : constants) print_warnings({io::constant_atom_note(atom, v)});
    dfa_states = dfa.num_states();
    game::DfaView view = game::dfa_view(dfa, arena.task, io::scenario_aliases(sc, arena.task));
    phase("dfa");
    prod = game::build_product(g, view, eo);
    phase("product");
  }

  // Ground operators per action name.
  std::map<std::string, std::uint64_t> robot_by_action, human_by_action;
  for (auto op : arena.robot_ops) ++robot_by_action[arena.task.operators[op].name];
  for (auto op : arena.human_ops) ++human_by_action[arena.task.operators[op].name];
  const std::vector<std::uint32_t> sizes = arena.state_domain_sizes();
  std::vector<std::string> var_names;
  for (const auto& v : arena.task.variables) var_names.push_back(v.name);
  if (arena.human_bound) var_names.push_back("human-bound-counter");
  unsigned total_bits = 0;
  for (auto s : sizes) total_bits += bits_for(s);
  const std::uint64_t edges = game::reference_edges(g.graph, arena.turns);
  const double explore_s = times["explore"];

  if (a.json) {
    nlohmann::json j;
    j["domain"] = domain;
    j["problem"] = sc.problem;
    j["turns"] = game::turn_model_name(arena.turns);
    j["human_bound"] = arena.human_bound ? nlohmann::json(*arena.human_bound) : nlohmann::json();
    j["robot_operators"] = arena.robot_ops.size();
    j["human_operators"] = arena.human_ops.size();
    j["robot_operators_by_action"] = robot_by_action;
    j["human_operators_by_action"] = human_by_action;
    nlohmann::json owners = nlohmann::json::array();
    for (const auto& o : arena.owners)
      owners.push_back({{"action", o.action},
                        {"owner", o.human ? "human" : "robot"},
                        {"reason", o.reason},
                        {"operators", o.operators}});
    j["actions"] = owners;
    nlohmann::json vars = nlohmann::json::array();
    for (std::size_t i = 0; i < sizes.size(); ++i)
      vars.push_back({{"name", var_names[i]}, {"size", sizes[i]}, {"bits", bits_for(sizes[i])}});
    j["variables"] = vars;
    j["state_bits"] = total_bits;
    j["states"] = g.graph.num_states();
    j["edges"] = edges;
    j["choices"] = g.graph.num_choices();
    j["responses"] = g.graph.num_edges();
    if (prod) {
      j["product"] = {{"states", prod->graph.num_states()},
                      {"edges", game::reference_edges(prod->graph, arena.turns)},
                      {"accepting", prod->num_accepting()},
                      {"dfa_states", dfa_states}};
    } else {
      j["product"] = nullptr;
    }
    j["warnings"] = warnings;
    nlohmann::json t = times;
    t["total"] = total;
    j["time_s"] = t;
    j["memory_mb"] = peak_memory_mb();
    std::cout << j.dump(2) << '\n';
    return 0;
  }

  auto list = [](const std::map<std::string, std::uint64_t>& m) {
    std::string s;
    for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k + " " + std::to_string(v);
    return s;
  };
  std::cout << "domain            " << domain << '\n'
            << "problem           " << sc.problem << '\n'
            << "turn model        " << game::turn_model_name(arena.turns);
  if (arena.human_bound) std::cout << ", human bound " << *arena.human_bound;
  std::cout << '\n'
            << "robot operators   " << arena.robot_ops.size() << " (" << list(robot_by_action)
            << ")\n"
            << "human operators   " << arena.human_ops.size() << " (" << list(human_by_action)
            << ")\n"
            << "actions           (owner: why)\n";
  for (const auto& o : arena.owners)
    std::cout << "  " << o.action << "  " << (o.human ? "human" : "robot") << ": " << o.reason
              << " (" << o.operators << " operators)\n";
  std::cout << "variables         " << sizes.size() << " (" << total_bits << " bits)\n";
  for (std::size_t i = 0; i < sizes.size(); ++i)
    std::cout << "  " << var_names[i] << "  size " << sizes[i] << ", " << bits_for(sizes[i])
              << " bits\n";
  std::cout << "states            " << g.graph.num_states() << '\n'
            << "edges             " << edges;
  if (edges != g.graph.num_edges()) std::cout << " (" << g.graph.num_edges() << " responses)";
  std::cout << '\n';
  if (explore_s > 0) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.3g states/s, %.3g edges/s", g.graph.num_states() / explore_s,
                  g.graph.num_edges() / explore_s);
    std::cout << "exploration       " << buf << '\n';
  }
  if (prod)
    std::cout << "dfa states        " << dfa_states << '\n'
              << "product states    " << prod->graph.num_states() << '\n'
              << "product edges     " << game::reference_edges(prod->graph, arena.turns) << '\n'
              << "product accepting " << prod->num_accepting() << '\n';
  std::cout << "time (s)          ";
  bool first = true;
  for (const char* p : {"translate", "explore", "dfa", "product"}) {
    auto it = times.find(p);
    if (it == times.end()) continue;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s %.4f", first ? "" : ", ", p, it->second);
    std::cout << buf;
    first = false;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, ", total %.4f\n", total);
  std::cout << buf;
  return 0;
}

}  // namespace

Command register_game(CLI::App& root) {
  auto args = std::make_shared<GameArgs>();
  CLI::App* app = root.add_subcommand(
      "game",
      "Build the robot-vs-human game (and its product with a task's DFA); print sizes and times");
  add_world_options(app, args->world, TaskUse::optional);
  app->add_flag("--json", args->json, "One JSON object on stdout");
  app->add_option("--max-states", args->max_states,
                  "Stop (exit 1) beyond this many game/product states (an integer >= 1)")
      ->check(integer_range(1, UINT64_MAX));
  add_limit_options(app, args->limits, false);
  return Command{app, [args, app]() { return run_game(*args, app); }};
}

}  // namespace quasar::cli
