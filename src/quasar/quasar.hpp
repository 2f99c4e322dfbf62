// quasar — the library's façade: load a scenario or a world (PDDL domain + problem) and an
// LTLf task, solve it with an objective and an engine, and read the value, the strategy and
// rollouts, without the module internals. Everything here uses only standard types; the
// work is done by io::run_pipeline, the same path `quasar solve` takes, so every objective
// and engine the CLI has is reachable by its name; the run options are those of
// SolveOptions below, a subset of the CLI's (no state order, store or memory limit).
//
//   #include <quasar/quasar.hpp>
//   quasar::Problem p;
//   p.scenario = "examples/aria-lab/scenario.json";
//   quasar::Result r = quasar::solve(p);               // throws quasar::Error
//   if (r.winning()) std::cout << *r.value() << "\n";   // the min budget: 28
//   for (const auto& a : r.optimal_actions(r.strategy().front().atoms)) std::cout << a;
//   quasar::Rollout play = r.rollout("adversarial");
//
// Errors: quasar::Error (common/error.hpp) with kind() and, for input errors, location()
// (file, line, column). Results are immutable and cheap to copy (shared state).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace quasar {

class Progress;

/// The library's version ("0.1.0").
std::string version();

/// What to solve. A scenario file (JSON, docs/formats.md) and/or the world and task given
/// directly; everything set here overrides the file (empty / nullopt = the file's setting,
/// else the default). Paths are relative to the current directory.
struct Problem {
  std::string scenario;                        ///< scenario file
  std::string domain;                          ///< PDDL domain
  std::string problem;                         ///< PDDL problem
  std::string task;                            ///< LTLf formula (Spot syntax), e.g. "F(p01 & p22)"
  std::map<std::string, std::string> aliases;  ///< {"p01": "on(b0,l1)"}, added to the file's
  std::optional<bool> alias_pij;               ///< the reference's pij = on(bi,lj)
  std::vector<std::string> facts;              ///< static atoms added to :init, e.g. "top(l2)"
  std::map<std::string, double> set;           ///< numeric PDDL functions NAME = VALUE
  std::optional<double> weight;                ///< weighting factor f
  std::string turns;                           ///< "reactive" | "sequential" | "alternating"
  std::optional<std::uint32_t> human_bound;    ///< bound K on human interventions
  /// Which actions are the human's: name prefixes and/or whole names (default: the prefix
  /// "human"); either one given replaces both defaults, as --human-prefix/--human-action.
  std::vector<std::string> human_prefixes;
  std::vector<std::string> human_actions;
  std::optional<bool> unit_costs;  ///< every robot action costs 1
};

/// How to solve it; empty strings keep the scenario's setting (else the CLI's default).
struct SolveOptions {
  /// "minmax" | "coop" | "qual" | "regret" | "admissible" | "admissible-winning" |
  /// "best-effort" (as `solve --objective`)
  std::string objective;
  std::string engine;  ///< "explicit" | "symbolic"
  std::string tr;      ///< "monolithic" | "partitioned" (symbolic)
  /// explicit "vi" | "dijkstra" (regret: "vi" | "fast"); symbolic "vi" | "cost-layered"
  std::string algorithm;
  std::string product;       ///< "full" | "reachable"
  std::string ltlf_backend;  ///< "native" | "mona"
  /// 0 = none; else a finite number of seconds > 0 (above 1e9: no practical limit), NaN,
  /// infinity and negatives are Error(usage); Error(time_limit) when it passes.
  double timeout_s = 0;
  std::uint64_t node_limit = 0;  ///< decision-diagram nodes (symbolic); 0 = none
  bool verify = false;           ///< re-check the strategy with the independent checker
  /// regret: the budget B (>= the min budget); admissible objectives: any B >= 0
  std::optional<std::int64_t> budget;
  std::string reg_factor;        ///< regret, admissible: B = ceil(F x min budget); "" = 1.25
  bool count_graphs = false;     ///< regret, fast algorithm: also count G^u / G^br
  Progress* progress = nullptr;  ///< phase / step reports (common/limits.hpp); not owned
};

/// The memory of a regret strategy: the robot's cost so far u and the best alternative so
/// far b (nullopt = none yet). The initial memory is {0, nullopt}.
struct RegretMemory {
  std::int64_t u = 0;
  std::optional<std::int64_t> b;
  bool operator==(const RegretMemory&) const = default;
};

/// A state of the strategy's outcome (every state the robot's strategy can reach against
/// any human behaviour), in breadth-first order from the initial state (index 0).
struct StrategyState {
  std::vector<std::string> atoms;      ///< true ground atoms, e.g. "on(b0,l1)"
  std::optional<std::uint32_t> k;      ///< human interventions left (bounded games)
  std::uint32_t dfa = 0;               ///< task DFA state
  std::optional<RegretMemory> memory;  ///< regret strategies only
  bool accepting = false;              ///< the task is done
  std::optional<std::int64_t> value;   ///< nullopt = losing (regret: the regret value)
  std::optional<std::string> action;   ///< the robot's (deterministic) action
  std::vector<std::string> optimal;    ///< every optimal action (action is the first)
  struct Successor {
    std::string human;   ///< the human's response ("pass" = none)
    std::size_t to = 0;  ///< index of the next state
  };
  std::vector<Successor> successors;
};

/// One step of a rollout.
struct RolloutStep {
  std::vector<std::string> atoms;  ///< the state before the step
  std::optional<std::uint32_t> k;
  std::uint32_t dfa = 0;
  std::optional<RegretMemory> memory;  ///< regret strategies only
  std::optional<std::int64_t> value;   ///< its value
  std::string robot;                   ///< the robot's action
  std::string human;                   ///< the human's response ("pass")
  std::int64_t cost = 0;
  std::int64_t cost_so_far = 0;
};

struct Rollout {
  std::string policy;  ///< the human policy played
  std::vector<RolloutStep> steps;
  std::vector<std::string> final_atoms;  ///< where the play ended
  bool reached = false;                  ///< the task was completed
  std::string end;                       ///< why the play stopped
  std::int64_t total_cost = 0;
  std::optional<std::int64_t> regret;  ///< regret strategies: the play's regret
};

/// A solved problem. Copies share the solved game.
class Result {
 public:
  /// The objective solved: "minmax", "coop", "qual" or "regret".
  std::string objective() const;
  bool winning() const;
  /// The objective's value at the initial state (min budget, cooperative value, 0 for a
  /// qualitative win, the regret); nullopt when there is no winning strategy.
  std::optional<std::int64_t> value() const;
  /// Fixed-point iterations (regret: of the regret game; 0 when not computed).
  std::uint32_t iterations() const;
  /// The `quasar solve --json` object (docs/formats.md, "quasar-result/1"), as JSON text.
  std::string json() const;
  /// The world's warnings (io::world_warnings; the "warnings" list of json()): no action
  /// is the human's, a human action has a cost, the problem names another domain; then
  /// what resolving the options changed (e.g. an algorithm the objective has no solver for).
  std::vector<std::string> warnings() const;

  /// Optimal robot actions at a state given by its true atoms (atom spellings or the
  /// problem's aliases; a variable none of whose atoms is listed takes its "none" value).
  /// dfa: the task DFA state (default: the initial one); k: interventions left (default:
  /// the bound). The first is the strategy's deterministic choice; empty at accepting or
  /// losing states. memory: regret strategies only (default: the initial memory).
  /// Throws Error(input) naming an unknown atom (and the closest ones), Error(usage) for a
  /// state that lists two values of one variable or misses one.
  std::vector<std::string> optimal_actions(const std::vector<std::string>& atoms,
                                           std::optional<std::uint32_t> dfa = std::nullopt,
                                           std::optional<std::uint32_t> k = std::nullopt,
                                           std::optional<RegretMemory> memory = std::nullopt) const;
  /// The value at such a state (nullopt = losing; regret: the regret value).
  std::optional<std::int64_t> value_at(const std::vector<std::string>& atoms,
                                       std::optional<std::uint32_t> dfa = std::nullopt,
                                       std::optional<std::uint32_t> k = std::nullopt,
                                       std::optional<RegretMemory> memory = std::nullopt) const;
  /// The DFA state after reading the label of a state (atoms) from DFA state `from`.
  std::uint32_t dfa_step(std::uint32_t from, const std::vector<std::string>& atoms) const;
  std::uint32_t dfa_initial() const;

  /// The strategy's outcome; at most max_states states (0 = all).
  std::vector<StrategyState> strategy(std::size_t max_states = 0) const;
  /// The strategy file `solve --strategy-out` writes ("quasar-strategy/1"; regret:
  /// "quasar-regret-strategy/1"; a lost min-max, cooperative or qualitative game: the
  /// human's counter-strategy, "quasar-counter-strategy/1"), as JSON text.
  std::string strategy_json() const;
  /// Why a game is lost: the "explanation" object of `solve --json` (dead step, moves that
  /// matter, largest realizable human bound, blockable conjuncts, witness; docs/formats.md)
  /// as JSON text, or "" when the robot wins. conjuncts: also re-solve the task without
  /// each top-level conjunct (else "blockable_conjuncts" is null).
  std::string explanation_json(bool conjuncts = true) const;
  /// A play against a human policy: "adversarial" | "cooperative" | "pass" | "random" |
  /// "epsilon-greedy" (cooperative, but a random response with probability epsilon).
  /// Every objective, admissible ones included (their positions carry memory).
  Rollout rollout(const std::string& policy = "adversarial", std::uint64_t seed = 0,
                  std::uint32_t max_steps = 1000, double epsilon = 0.1) const;
  /// The same play as JSON text ("quasar-rollout/1"; regret: "quasar-regret-rollout/1").
  std::string rollout_json(const std::string& policy = "adversarial", std::uint64_t seed = 0,
                           std::uint32_t max_steps = 1000, double epsilon = 0.1) const;
  /// `solve --simulate N` as JSON text ("quasar-simulation/1"): N rollouts per human type
  /// (adversarial, cooperative, random, epsilon-greedy), success rate and mean cost with
  /// their 95% confidence half-widths.
  std::string simulation_json(std::uint64_t runs, std::uint64_t seed = 0,
                              std::uint32_t max_steps = 1000, double epsilon = 0.1) const;
  /// The same play in the format `quasar play --record` writes and `quasar view` reads
  /// ("quasar-play/1", docs/formats.md), as JSON text. Throws Error(usage) when there is no
  /// winning strategy.
  std::string play_json(const std::string& policy = "adversarial", std::uint64_t seed = 0,
                        std::uint32_t max_steps = 1000) const;
  /// The self-contained replay page of that play (what `solve --html` writes), as HTML text.
  std::string play_html(const std::string& policy = "adversarial", std::uint64_t seed = 0,
                        std::uint32_t max_steps = 1000) const;
  /// The reachable product game as a PRISM-games model (`quasar export --format prism`).
  std::string prism_model() const;

  struct State;  ///< implementation

 private:
  friend Result solve(const Problem&, const SolveOptions&);
  std::shared_ptr<const State> state_;
};

/// Solves a problem. Throws quasar::Error: input (with file:line:column), usage (a bad
/// option value, naming it), time_limit, node_limit, memory_limit, io.
Result solve(const Problem& problem, const SolveOptions& options = {});

/// What if (`quasar analyze --json`, docs/formats.md): the min budget and cooperative value
/// per human bound K = 0 … max_human_bound, the regret per budget B, the min budget per
/// top-level conjunct of the task, as JSON text. One solve per point; options.timeout_s
/// bounds the whole sweep. Throws like solve().
std::string analyze_json(const Problem& problem, const SolveOptions& options = {},
                         std::uint32_t max_human_bound = 10);

/// The minimal DFA of an LTLf formula.
struct Dfa {
  std::vector<std::string> propositions;
  std::uint32_t num_states = 0;
  std::uint32_t initial = 0;
  std::vector<bool> accepting;  ///< per state
  struct Edge {
    std::uint32_t from = 0, to = 0;
    std::string guard;  ///< e.g. "p01 & !p22", "true"
  };
  std::vector<Edge> edges;
  std::string hoa;           ///< HOA text (`quasar dfa --hoa`)
  std::string dot;           ///< Graphviz text (`quasar dfa --dot`)
  std::string dot_ltlf2dfa;  ///< LTLf2DFA/MONA-style DOT (`quasar dfa --dot-ltlf2dfa`)
};

/// Translates an LTLf formula (finite non-empty traces) into its minimal DFA. backend:
/// "native" | "mona". Throws Error(input) with the formula position on a syntax error.
Dfa dfa(const std::string& formula, const std::string& backend = "native", double timeout_s = 0);

}  // namespace quasar
