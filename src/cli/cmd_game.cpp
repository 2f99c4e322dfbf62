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

/// The built game and the time of each phase.
struct BuiltGame {
  game::Arena arena;
  std::vector<std::string> warnings;
  game::ExplicitGame game;
  std::optional<game::ProductGame> product;
  std::uint32_t dfa_states = 0;
  std::map<std::string, double> times;
  double total = 0;
};

BuiltGame build_game(const io::Scenario& sc, const game::ExploreOptions& explore_options) {
  BuiltGame out;
  Stopwatch sw;
  auto phase = [&](const char* name) {
    double t = sw.lap();
    out.times[name] = t;
    out.total += t;
  };
  out.arena = io::load_world(sc, explore_options.deadline);
  const game::Arena& arena = out.arena;
  out.warnings = io::world_warnings(arena);
  print_warnings(out.warnings);  // on stderr under --json too, as every subcommand does
  phase("translate");
  out.game = game::explore(arena, explore_options);
  phase("explore");
  if (!sc.task.empty()) {
    // The same task automaton as `solve`: syntax errors named <task>, a constant atom
    // noted and fixed rather than an error.
    dd::Manager mgr;
    std::vector<std::pair<std::string, bool>> constants;
    const ltlf::Dfa dfa = io::task_dfa(sc, arena, mgr, explore_options.deadline, constants);
    for (const auto& [atom, v] : constants) print_warnings({io::constant_atom_note(atom, v)});
    out.dfa_states = dfa.num_states();
    game::DfaView view = game::dfa_view(dfa, arena.task, io::scenario_aliases(sc, arena.task));
    phase("dfa");
    out.product = game::build_product(out.game, view, explore_options);
    phase("product");
  }
  return out;
}

/// What the report lists about the world: ground operators per action name, the state
/// variables with their sizes and bits, and the edge count as the reference counts it.
struct GameSizes {
  std::map<std::string, std::uint64_t> robot_by_action, human_by_action;
  std::vector<std::uint32_t> sizes;
  std::vector<std::string> var_names;
  unsigned total_bits = 0;
  std::uint64_t edges = 0;
};

GameSizes game_sizes(const BuiltGame& b) {
  const game::Arena& arena = b.arena;
  GameSizes out;
  for (auto op : arena.robot_ops) ++out.robot_by_action[arena.task.operators[op].name];
  for (auto op : arena.human_ops) ++out.human_by_action[arena.task.operators[op].name];
  out.sizes = arena.state_domain_sizes();
  for (const auto& v : arena.task.variables) out.var_names.push_back(v.name);
  if (arena.human_bound) out.var_names.push_back("human-bound-counter");
  for (auto s : out.sizes) out.total_bits += bits_for(s);
  out.edges = game::reference_edges(b.game.graph, arena.turns);
  return out;
}

void print_game_json(const io::Scenario& sc, const BuiltGame& b, const GameSizes& z) {
  const game::Arena& arena = b.arena;
  const game::GameGraph& graph = b.game.graph;
  nlohmann::json j;
  j["domain"] = sc.domain;
  j["problem"] = sc.problem;
  j["turns"] = game::turn_model_name(arena.turns);
  j["human_bound"] = arena.human_bound ? nlohmann::json(*arena.human_bound) : nlohmann::json();
  j["robot_operators"] = arena.robot_ops.size();
  j["human_operators"] = arena.human_ops.size();
  j["robot_operators_by_action"] = z.robot_by_action;
  j["human_operators_by_action"] = z.human_by_action;
  nlohmann::json owners = nlohmann::json::array();
  for (const auto& o : arena.owners)
    owners.push_back({{"action", o.action},
                      {"owner", o.human ? "human" : "robot"},
                      {"reason", o.reason},
                      {"operators", o.operators}});
  j["actions"] = owners;
  nlohmann::json vars = nlohmann::json::array();
  for (std::size_t i = 0; i < z.sizes.size(); ++i)
    vars.push_back(
        {{"name", z.var_names[i]}, {"size", z.sizes[i]}, {"bits", bits_for(z.sizes[i])}});
  j["variables"] = vars;
  j["state_bits"] = z.total_bits;
  j["states"] = graph.num_states();
  j["edges"] = z.edges;
  j["choices"] = graph.num_choices();
  j["responses"] = graph.num_edges();
  if (b.product) {
    j["product"] = {{"states", b.product->graph.num_states()},
                    {"edges", game::reference_edges(b.product->graph, arena.turns)},
                    {"accepting", b.product->num_accepting()},
                    {"dfa_states", b.dfa_states}};
  } else {
    j["product"] = nullptr;
  }
  j["warnings"] = b.warnings;
  nlohmann::json t = b.times;
  t["total"] = b.total;
  j["time_s"] = t;
  j["memory_mb"] = peak_memory_mb();
  std::cout << j.dump(2) << '\n';
}

/// The "time (s)" line: the phases that ran, then the total.
void print_times(const BuiltGame& b) {
  std::cout << "time (s)          ";
  bool first = true;
  for (const char* p : {"translate", "explore", "dfa", "product"}) {
    auto it = b.times.find(p);
    if (it == b.times.end()) continue;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s %.4f", first ? "" : ", ", p, it->second);
    std::cout << buf;
    first = false;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, ", total %.4f\n", b.total);
  std::cout << buf;
}

void print_game_text(const io::Scenario& sc, const BuiltGame& b, const GameSizes& z) {
  const game::Arena& arena = b.arena;
  const game::GameGraph& graph = b.game.graph;
  auto list = [](const std::map<std::string, std::uint64_t>& m) {
    std::string s;
    for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k + " " + std::to_string(v);
    return s;
  };
  std::cout << "domain            " << sc.domain << '\n'
            << "problem           " << sc.problem << '\n'
            << "turn model        " << game::turn_model_name(arena.turns);
  if (arena.human_bound) std::cout << ", human bound " << *arena.human_bound;
  std::cout << '\n'
            << "robot operators   " << arena.robot_ops.size() << " (" << list(z.robot_by_action)
            << ")\n"
            << "human operators   " << arena.human_ops.size() << " (" << list(z.human_by_action)
            << ")\n"
            << "actions           (owner: why)\n";
  for (const auto& o : arena.owners)
    std::cout << "  " << o.action << "  " << (o.human ? "human" : "robot") << ": " << o.reason
              << " (" << o.operators << " operators)\n";
  std::cout << "variables         " << z.sizes.size() << " (" << z.total_bits << " bits)\n";
  for (std::size_t i = 0; i < z.sizes.size(); ++i)
    std::cout << "  " << z.var_names[i] << "  size " << z.sizes[i] << ", " << bits_for(z.sizes[i])
              << " bits\n";
  std::cout << "states            " << graph.num_states() << '\n'
            << "edges             " << z.edges;
  if (z.edges != graph.num_edges()) std::cout << " (" << graph.num_edges() << " responses)";
  std::cout << '\n';
  const double explore_s = b.times.at("explore");
  if (explore_s > 0) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.3g states/s, %.3g edges/s", graph.num_states() / explore_s,
                  graph.num_edges() / explore_s);
    std::cout << "exploration       " << buf << '\n';
  }
  if (b.product)
    std::cout << "dfa states        " << b.dfa_states << '\n'
              << "product states    " << b.product->graph.num_states() << '\n'
              << "product edges     " << game::reference_edges(b.product->graph, arena.turns)
              << '\n'
              << "product accepting " << b.product->num_accepting() << '\n';
  print_times(b);
}

int run_game(const GameArgs& a, CLI::App* app) {
  const io::Scenario sc = world_scenario(a.world, *app, TaskUse::optional);
  game::ExploreOptions explore_options;
  explore_options.deadline = apply_limits(a.limits, *app);
  explore_options.max_states = a.max_states;
  const BuiltGame built = build_game(sc, explore_options);
  const GameSizes sizes = game_sizes(built);
  if (a.json)
    print_game_json(sc, built, sizes);
  else
    print_game_text(sc, built, sizes);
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
