// quasar::synth solver registry — the one table of solvers. A row is one (engine, algorithm,
// store) with the objectives it solves, the product domain it iterates over by default,
// whether it needs the explicit game, what its iteration count means, and the function that
// runs it. Choosing a solver (defaults, validation and its messages), the CLI's choices and
// `quasar solve --list-engines`, the benchmarks and the engine-agreement tests all read this
// table; io::run_pipeline dispatches through solve(). Adding an engine: one file with its
// solve function and one row in registry.cpp (docs/design.md, "Adding an engine").
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "common/limits.hpp"
#include "common/settings.hpp"
#include "game/arena.hpp"
#include "game/compact_game.hpp"
#include "game/explicit_game.hpp"
#include "game/symbolic_game.hpp"
#include "game/turn_game.hpp"
#include "ltlf/dfa.hpp"
#include "synth/admissible.hpp"
#include "synth/regret.hpp"
#include "synth/solution.hpp"
#include "synth/stochastic.hpp"
#include "synth/symbolic_engine.hpp"

namespace quasar::synth {

using Algorithm = settings::Algorithm;
using ExplicitStore = settings::ExplicitStore;
using ProductDomain = settings::ProductDomain;

/// A set of objectives (one bit per settings::Objective value).
class ObjectiveSet {
 public:
  constexpr ObjectiveSet() = default;
  constexpr ObjectiveSet(std::initializer_list<Objective> objectives) {
    for (Objective o : objectives) bits_ |= std::uint32_t{1} << static_cast<unsigned>(o);
  }
  constexpr bool contains(Objective o) const { return (bits_ >> static_cast<unsigned>(o)) & 1U; }

 private:
  std::uint32_t bits_ = 0;
};

/// The phases a run timed (name -> seconds, in order).
using PhaseTimes = std::vector<std::pair<std::string, double>>;

/// Times one phase into `times` (and announces it to `progress`, if given).
class PhaseTimer {
 public:
  PhaseTimer(PhaseTimes& times, std::string name, Progress* progress);
  ~PhaseTimer();
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  PhaseTimes& times_;
  std::string name_;
  std::chrono::steady_clock::time_point start_;
};

/// What a run hands to a solver: the world, the task's DFA and, when the row needs it (or
/// the caller asked for it), the explicit game.
struct SolveInput {
  const game::Arena& arena;
  const ltlf::Dfa& dfa;
  const game::DfaView& dfa_view;
  std::shared_ptr<game::ExplicitGame> game;  ///< null unless built
};

/// The settings every solver may read (each reads the ones it has).
struct SolveSettings {
  Objective objective = Objective::minmax;
  ProductDomain domain = ProductDomain::reachable;
  TrMode tr = TrMode::partitioned;                               ///< symbolic rows
  settings::StateOrder order = settings::StateOrder::automatic;  ///< symbolic rows
  /// Symbolic rows' relation form and human-part split (performance knobs; benchmarks).
  game::RelationForm relations = game::RelationForm::framed;
  game::HumanParts human_parts = game::HumanParts::automatic;
  BudgetChoice budget;  ///< regret and admissible rows
  /// Regret (fast row): also count G^u / G^br; admissible rows: the unrolled graph.
  bool count_graphs = false;
  AdmissibleRanking admissible_ranking = AdmissibleRanking::plain;  ///< admissible rows
  bool utility_zero_code = false;  ///< regret, symbolic row: §9.4's cooperative count
  /// Stochastic rows: the human's distribution (validated against the arena); null elsewhere.
  const HumanDistribution* human = nullptr;
  Deadline deadline;
  std::uint64_t node_limit = 0;
  Progress* progress = nullptr;
  /// Explicit rows: explore the quotient (the compact row; graph rows get it as the game).
  const game::Symmetry* symmetry = nullptr;
  unsigned threads = 1;  ///< explicit rows: game::ExploreOptions::threads
};

/// What a solver produced (one of solution / regret / admissible / expected /
/// budget_probability) and what it built.
struct SolveOutput {
  std::shared_ptr<game::ProductGame> product;  ///< graph-store rows
  std::shared_ptr<game::CompactGame> compact;  ///< compact-store row
  std::shared_ptr<game::TurnGame> turn_game;   ///< admissible rows
  std::unique_ptr<Solution> solution;          ///< minmax / coop / qual
  std::unique_ptr<RegretSolution> regret;
  std::optional<AdmissibleResult> admissible;
  std::shared_ptr<StochasticMdp> mdp;  ///< stochastic rows: the product under the human
  std::optional<ExpectedResult> expected;
  std::optional<BudgetResult> budget_probability;
  PhaseTimes times;
};

using SolveFunction = void (*)(const SolveInput&, const SolveSettings&, SolveOutput&);

/// The symbolic engine's options for a row's settings (every symbolic row reads them here).
SymbolicOptions symbolic_options(const SolveSettings& settings, SymbolicAlgorithm algorithm);

/// One solver.
struct SolverRow {
  /// Stable identifier ("explicit-compact"): what --list-engines and the benchmarks call it.
  const char* name = nullptr;
  Engine engine = Engine::explicit_state;
  Algorithm algorithm = Algorithm::vi;
  std::optional<ExplicitStore> store = std::nullopt;  ///< explicit rows only
  ObjectiveSet objectives{};
  /// The row chosen for its engine and objectives when no algorithm (and no store) is named.
  bool is_default = false;
  /// The fastest explicit solver of its objectives: a scenario's algorithm that does not
  /// apply to the objective the user switched to becomes the new objective's fastest one.
  bool fastest = false;
  ProductDomain default_domain = ProductDomain::reachable;
  bool takes_domain = false;         ///< --product applies
  bool needs_game = false;           ///< needs the explicit game (SolveInput::game)
  bool takes_budget = false;         ///< --budget / --reg-factor apply
  const char* iterations = nullptr;  ///< what the iteration count means; nullptr: none
  const char* summary = nullptr;     ///< one line for --list-engines
  SolveFunction solve = nullptr;
};

/// Every solver, in the order --list-engines prints them.
std::span<const SolverRow> solver_rows();

/// A user's request: what was named (nullopt = not named, the table's default).
struct SolverRequest {
  Objective objective = Objective::minmax;
  Engine engine = Engine::explicit_state;
  std::optional<Algorithm> algorithm;
  std::optional<ExplicitStore> store;
  std::optional<ProductDomain> domain;
};

/// The row a request selects, the settings it resolves to, and what the resolution changed
/// or ignored (warnings for the user; empty when the request was taken as given).
struct SolverChoice {
  const SolverRow* row = nullptr;
  ProductDomain domain = ProductDomain::reachable;
  std::vector<std::string> notes;
};

/// Validates `request` against the table and picks its row. Throws Error(usage) naming what
/// does not fit and what would (e.g. the algorithms the engine has for the objective).
SolverChoice choose_solver(const SolverRequest& request);

/// Runs the chosen row. `input.game` must be set when the row needs the explicit game.
SolveOutput solve(const SolverChoice& choice, const SolveInput& input,
                  const SolveSettings& settings);

/// A scenario's algorithm after the user switched the engine or the objective without
/// naming one: nullopt if it applies to (objective, engine); else the new objective's
/// fastest algorithm on that engine if the old one was a fastest one, else the table's
/// default (the returned value; the caller reports the change).
std::optional<Algorithm> settle_algorithm(Objective objective, Engine engine,
                                          Algorithm scenario_algorithm);

/// The algorithm the table picks for (objective, engine) when none is named.
Algorithm default_algorithm(Objective objective, Engine engine);

/// Whether some row solves `objective` with a budget (--budget / --reg-factor apply).
bool takes_budget(Objective objective);
/// "regret, admissible, admissible-winning, best-effort or probability": the objectives that
/// take one.
std::string budget_objectives_text();

/// Checks a budget request before any work: not both a budget and a factor, no negative
/// budget, a factor that parses, and an objective that takes one. Throws Error(usage).
/// `reg_factor` is as written ("" = the default 1.25).
BudgetChoice check_budget(Objective objective, const std::optional<std::int64_t>& budget,
                          const std::string& budget_name, const std::string& reg_factor);

/// The admissible objectives' budget B on `game`: the given one, or ceil(F x min budget).
/// Throws Error(usage) for a negative budget or a game with no min budget and no budget.
std::int64_t admissible_budget(const game::TurnGame& game, const BudgetChoice& choice);
/// The same from the min budget itself (nullopt: the robot cannot always finish).
std::int64_t admissible_budget(std::optional<std::int64_t> min_budget, const BudgetChoice& choice);

/// synth::AdmissibleObjective of an admissible settings::Objective.
AdmissibleObjective admissible_objective(Objective objective);

}  // namespace quasar::synth
