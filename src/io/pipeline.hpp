// quasar::io pipeline — scenario → translate (PDDL) → arena → DFA → explicit game →
// product → solve (explicit or symbolic) → verify, with per-phase times, a Deadline and a
// node limit. The CLI is a thin layer over run_pipeline; tests call it directly.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/limits.hpp"
#include "dd/dd.hpp"
#include "game/arena.hpp"
#include "game/compact_game.hpp"
#include "game/explicit_game.hpp"
#include "game/turn_game.hpp"
#include "io/scenario.hpp"
#include "io/symmetry_run.hpp"
#include "ltlf/dfa.hpp"
#include "synth/admissible.hpp"
#include "synth/checker.hpp"
#include "synth/engine_choice.hpp"
#include "synth/registry.hpp"
#include "synth/regret.hpp"
#include "synth/regret_checker.hpp"
#include "synth/solution.hpp"
#include "synth/stochastic.hpp"
#include "synth/stochastic_check.hpp"

namespace quasar::io {

struct RunOptions {
  Deadline deadline;
  std::uint64_t node_limit = 0;  ///< decision-diagram nodes (symbolic engine); 0 = none
  bool verify = true;            ///< run the independent checker
  bool all_optimal = false;      ///< checker: follow every optimal action
  /// Build the explicit game even for the symbolic engine (needed by verify, rollouts and
  /// strategy output; the pipeline builds it whenever verify is set).
  bool need_explicit_game = true;
  Progress* progress = nullptr;
  /// Regret, fast algorithm: also count G^u / G^br as the reference does (a separate BFS).
  bool count_graphs = false;
  /// --objective admissible: the refined ranking (no budget).
  synth::AdmissibleRanking admissible_ranking = synth::AdmissibleRanking::plain;
  /// Regret, symbolic engine: reproduce the reference's §9.4 cooperative iteration count.
  bool utility_zero_code = false;
  /// Symmetry reduction of the explicit min-max / coop / qual engines (io/symmetry_run.hpp).
  game::SymmetryMode symmetry = game::SymmetryMode::off;
  /// Threads of the explicit game's exploration (game::ExploreOptions::threads); results
  /// are the same for every count.
  unsigned threads = 1;
};

/// Everything a run produced. Not movable (the DFA view refers to the DFA); members are
/// declared so that the manager outlives the DFA and the solution.
struct RunResult {
  Scenario scenario;
  std::unique_ptr<dd::Manager> manager;
  game::Arena arena;
  ltlf::Dfa dfa;
  game::DfaView dfa_view;
  std::shared_ptr<game::ExplicitGame> game;       ///< null if not built
  std::shared_ptr<game::ProductGame> product;     ///< explicit engine, graph store only
  std::shared_ptr<game::CompactGame> compact;     ///< explicit engine, compact store only
  std::unique_ptr<synth::Solution> solution;      ///< minmax / coop / qual
  std::unique_ptr<synth::RegretSolution> regret;  ///< regret objective
  std::optional<synth::RegretCheckResult> regret_check;
  /// Admissible objectives: the product as a turn-based game, and the permissive strategy.
  std::shared_ptr<game::TurnGame> turn_game;
  std::optional<synth::AdmissibleResult> admissible;
  std::optional<synth::CheckResult> check;
  /// Stochastic objectives (expected / probability): the human's distribution, the MDP
  /// (over the reachable product's states and choices), the result and its check.
  synth::HumanDistribution human;
  std::shared_ptr<synth::StochasticMdp> mdp;
  std::optional<synth::ExpectedResult> expected;
  std::optional<synth::BudgetResult> budget_probability;
  std::optional<synth::StochasticCheck> stochastic_check;
  synth::PhaseTimes times;      ///< phase -> seconds, in order
  std::uint64_t bool_vars = 0;  ///< bits of one product state (symbolic: its own count)
  /// Task propositions that are well-formed atoms with a constant value (false: no
  /// reachable state has it, e.g. on(b0,else); true: a static atom), fixed in the DFA.
  std::vector<std::pair<std::string, bool>> constant_props;
  /// The registry row that solved the run (synth/registry.hpp).
  const synth::SolverRow* solver = nullptr;
  /// Symmetry reduction (set unless RunOptions::symmetry is off).
  std::optional<SymmetryInfo> symmetry;
  /// `--engine auto` (the default): the row it picked and why; empty when the engine was named.
  std::optional<synth::EngineChoice> engine_choice;
  /// What resolving the scenario's settings changed or ignored (warnings for the user).
  std::vector<std::string> notes;

  RunResult() = default;
  RunResult(const RunResult&) = delete;
  RunResult& operator=(const RunResult&) = delete;
  /// The robot can force the task (admissible objectives: within the budget).
  bool winning() const;
  /// The run has a strategy to play (winning(), or an admissible strategy that is not empty).
  bool playable() const;
  double total_seconds() const;
};

/// The scenario's world: its files translated and split into robot and human actions
/// (the pipeline's first phase; `quasar game` uses it alone).
game::Arena load_world(const Scenario& scenario, const Deadline& deadline = {});

/// The warnings about a world that every subcommand which builds it prints (and puts in
/// its --json "warnings" list): the translator's (the problem names another domain) and
/// make_arena's (no action is the human's; a human action has a cost), in order.
std::vector<std::string> world_warnings(const game::Arena& arena);

/// Runs the whole pipeline. Throws quasar::Error (input/io for bad files or formulas,
/// time_limit, node_limit, usage for unsupported combinations).
std::unique_ptr<RunResult> run_pipeline(const Scenario& scenario, const RunOptions& options = {});

/// The aliases a scenario defines (alias_pij first, explicit aliases override).
game::AliasTable scenario_aliases(const Scenario& sc, const pddl::Task& task);

}  // namespace quasar::io
