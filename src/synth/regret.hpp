// quasar::synth regret — the contract every regret-minimising engine implements
// (REFERENCE-SEMANTICS.md §5.4, §6; quirks §9.2, 9.4, 9.9, 9.10, 9.13).
//
// Pipeline: min budget (min-max value of the weighted product, §5.1) → budget B (§5.4) →
// graph of utility G^u, states (s, z, u) (§6.1) → cooperative values cVal per (s, z, u,
// robot action) (§6.2; over-budget actions ∞, §9.2) → best alternatives ba per robot action,
// shared by every human response (§6.3, §9.10) → graph of best response G^br, states
// (s, z, u, b) (§6.4) → min-max on G^br → regret value and a finite-memory strategy (§6.5).
//
// Engines (selected by RegretOptions::engine / algorithm, all giving the same values):
//   explicit + reference: the oracle (regret_explicit.cpp) — builds G^u and G^br by BFS
//                         exactly as the reference does and always reports every count;
//   explicit + fast:      quasar's own algorithm (regret_fast.cpp); counts optional;
//   symbolic + reference: the paper's symbolic variant (regret_symbolic.cpp).
//
// Counting conventions (the §8.2 vectors decide any doubt):
//   states     = expanded (non-accepting, non-trap) states of the BFS;
//   leaves     = distinct accepting states reached (not expanded);
//   edges      = one per (expanded state, within-budget robot action, human response),
//                plus ONE trap edge per (expanded state, over-budget robot action) — the
//                §8.2 edge counts (1445, 2223, 30, ...) decide this; the symbolic
//                reference does not count edges (null);
//   leaf_values = G^u: the set of leaf utilities u; G^br: the set of leaf regrets
//                u − min(u, b); ascending;
//   fp_layer   = (largest utility of any generated state, the trap's B included) + c_max,
//                c_max = the largest robot action cost (the BFS stops after c_max empty
//                layers).
// Iterations (§5.1 convention: the first k ≥ 0 with W_k = W_{k−1}, W_{−1} ≡ ∞):
//   minmax = the min-budget game on every (reachable game state, DFA state) pair;
//   coop   = min-min on G^u (leaves worth their utility, edges 0);
//   regret = min-max on G^br (leaves worth their regret, edges 0, trap losing).
// Any count or iteration an engine does not compute is std::nullopt ("null" in --json).
//
// Contract shared by the regret engines, the pipeline, the checker and the CLI; stable —
// add to it, do not change it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/limits.hpp"
#include "dd/dd.hpp"
#include "game/arena.hpp"
#include "game/explicit_game.hpp"
#include "synth/solution.hpp"

namespace quasar::ltlf {
class Dfa;
}

namespace quasar::synth {

/// Which algorithm of an engine: the reference's pipeline (with its counts) or quasar's
/// own faster one. CLI spelling: --algorithm vi (reference) | fast.
enum class RegretAlgorithm { reference, fast };

/// A non-negative exact decimal factor num/den (den a power of ten), so that
/// B = ceil(F × min_budget) is computed without floating-point surprises.
struct RegFactor {
  std::int64_t num = 5;  ///< default 1.25 = 5/4 (the reference's reg_factor)
  std::int64_t den = 4;
};

/// Parses a plain decimal ("1.25", "2", "1.1"; no exponent) into a RegFactor; throws
/// Error(usage) naming `option` when it is not one or is < 1.
RegFactor parse_reg_factor(const std::string& text, const std::string& option = "--reg-factor");

/// The one check that a budget and a factor are not both given: Error(usage) "give
/// <budget_name> or <factor_name>, not both" (names as the caller's user writes them:
/// "--budget" / "--reg-factor", a scenario file's "\"budget\"", the façade's "a budget").
inline void check_budget_or_factor(bool budget, bool factor, const std::string& budget_name,
                                   const std::string& factor_name) {
  if (budget && factor)
    throw Error(ErrorKind::usage, "give " + budget_name + " or " + factor_name + ", not both");
}

/// How B is chosen: a given budget, or ceil(factor × min budget) (§5.4).
struct BudgetChoice {
  std::optional<std::int64_t> budget;  ///< --budget B; wins when set
  RegFactor factor;                    ///< --reg-factor F otherwise
  /// How messages name the budget: "--budget", or a scenario file's "\"budget\" (FILE)".
  std::string budget_name = "--budget";
};

/// B for a finite min budget. Throws Error(usage) for a negative budget, a budget below the
/// min budget, or a factor < 1 (messages name --budget / --reg-factor); checked arithmetic
/// (Error(usage) on overflow).
std::int64_t resolve_budget(dd::Value min_budget, const BudgetChoice& choice);

/// The largest B the unrolling engines take (the reference pipeline `vi` and the symbolic
/// engine build one utility layer per unit of budget: their work grows with B itself).
inline constexpr std::int64_t kMaxUnrolledBudget = std::int64_t{1} << 12;

/// Error(usage) naming how B was chosen (choice.budget_name or --reg-factor) when B exceeds
/// kMaxUnrolledBudget; `engine` names the unrolling engine, `instead` what to use instead.
void check_unrolled_budget(std::int64_t budget, const BudgetChoice& choice,
                           const std::string& engine, const std::string& instead);

struct RegretOptions {
  BudgetChoice budget;
  Engine engine = Engine::explicit_state;
  TrMode tr = TrMode::partitioned;  ///< symbolic engine only
  RegretAlgorithm algorithm = RegretAlgorithm::reference;
  /// Fast engine: also compute the G^u / G^br counts (by a separate BFS). The reference
  /// engines always count.
  bool count_graphs = false;
  /// Symbolic reference only: emulate the utility all-zero-code artefact of §9.4 (the
  /// reference's symbolic coop iteration count, e.g. 5 instead of 4 when B + 1 = 2^k).
  /// Values never change. Other engines ignore it.
  bool utility_zero_code = false;
  Deadline deadline;
  std::uint64_t node_limit = 0;  ///< decision-diagram nodes (symbolic); 0 = none
  /// Explicit engines: stop with Error(memory_limit) beyond this many G^u + G^br states
  /// (0 = no limit).
  std::uint64_t max_states = 0;
  Progress* progress = nullptr;  ///< not owned; may be null
};

/// Sizes of G^u or G^br as the reference counts them (see the top of this file).
struct RegretGraphCounts {
  std::uint64_t states = 0;
  std::uint64_t leaves = 0;
  std::optional<std::uint64_t> edges;
  std::vector<dd::Value> leaf_values;  ///< ascending, distinct
  std::optional<std::uint32_t> fp_layer;
};

struct RegretIterations {
  std::optional<std::uint32_t> minmax;
  std::optional<std::uint32_t> coop;
  std::optional<std::uint32_t> regret;
};

/// What a regret run reports. With no winning min-max strategy: min_budget = budget =
/// coop_value = regret = kInf, no counts, and the strategy is empty (value kInf everywhere).
struct RegretReport {
  dd::Value min_budget = dd::kInf;
  dd::Value budget = dd::kInf;
  dd::Value coop_value = dd::kInf;  ///< cooperative optimum on G^u: W*(s0, z0, 0)
  dd::Value regret = dd::kInf;      ///< W*(s0, z0, 0, ∞) of the regret game
  std::optional<RegretGraphCounts> graph_of_utility;
  std::optional<RegretGraphCounts> graph_of_best_response;
  RegretIterations iterations;
  /// The finite best-alternative values that occur in G^u (ba_set without ∞), ascending;
  /// nullopt if not computed.
  std::optional<std::vector<dd::Value>> best_alternatives;
  /// Engine statistics for reports (the typed fields of solution.hpp; a regret engine's own
  /// counters, e.g. the symbolic engine's utility_bits or phase times, as extras).
  EngineStats stats;
};

/// The solved regret game: the report and the finite-memory strategy. A G^br state is
/// named by the game-state variable values (as synth::Solution / ExplicitGame::state_values),
/// the DFA state, the utility u (robot cost so far) and b (best alternative so far; kInf =
/// none yet). The initial G^br state is (initial game state, DFA initial, 0, kInf).
///
/// Queries are defined on every state of G^br (the reachable (s, z, u, b)); elsewhere an
/// engine may answer kInf / empty or the answer of an equivalent state.
class RegretSolution {
 public:
  virtual ~RegretSolution() = default;
  virtual const RegretReport& report() const = 0;

  /// Regret-game value W* of (s, z, u, b): at an accepting DFA state the leaf regret
  /// u − min(u, b); kInf if the robot cannot finish within the budget from there.
  virtual dd::Value value(std::span<const std::uint32_t> state, std::uint32_t dfa_state,
                          dd::Value u, dd::Value b) const = 0;
  /// Regret-optimal robot operators at (s, z, u, b) (indices into task.operators): every
  /// within-budget action a with max over human responses of W*(successor) = W*(s, z, u, b),
  /// ascending; the first is the deterministic choice. Empty at accepting or losing states.
  virtual std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> state,
                                                 std::uint32_t dfa_state, dd::Value u,
                                                 dd::Value b) const = 0;
  /// ba(s, z, u, op) of §6.3 (kInf when op is the only enabled robot action or no other
  /// action has a finite cVal within the budget). The successor's b is min(b, this).
  virtual dd::Value best_alternative(std::span<const std::uint32_t> state, std::uint32_t dfa_state,
                                     dd::Value u, std::uint32_t op) const = 0;
};

/// What an engine reads. `game` is the reachable explicit game (required by the explicit
/// engines; the symbolic engine may ignore it); `dfa` and `props` are for the symbolic
/// engine; `dfa_view` is the DFA with its propositions resolved to task facts.
struct RegretInput {
  const game::Arena& arena;
  const ltlf::Dfa& dfa;
  const game::DfaView& dfa_view;
  std::shared_ptr<const game::ExplicitGame> game;
};

/// Explicit engines (options.algorithm: reference = the oracle, fast = quasar's own).
/// Throw Error(usage) for a bad budget, Error(time_limit) / Error(memory_limit) at limits.
std::unique_ptr<RegretSolution> solve_regret_explicit(const RegretInput& input,
                                                      const RegretOptions& options);
std::unique_ptr<RegretSolution> solve_regret_fast(const RegretInput& input,
                                                  const RegretOptions& options);
/// The paper's symbolic variant (options.tr); built on branch regret-symbolic.
std::unique_ptr<RegretSolution> solve_regret_symbolic(const RegretInput& input,
                                                      const RegretOptions& options);

}  // namespace quasar::synth
