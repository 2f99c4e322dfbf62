// quasar::settings — the enumerated settings a user can choose (objective, engine,
// transition relation, algorithm, turn model, product domain) and the one table that maps
// each value to its name (and accepted alternative spelling). Modules re-export the enums
// under their own namespace (synth::Objective, game::TurnModel, ...); parsing and printing
// go through this table only, so a name cannot drift between a flag, a scenario key and
// an output.
#pragma once

#include <array>
#include <cctype>
#include <string>
#include <string_view>

#include "common/error.hpp"

namespace quasar::settings {

/// regret: see synth/regret.hpp (its engines return a RegretSolution, not a Solution).
/// admissible, admissible_winning, best_effort: see synth/admissible.hpp (permissive
/// strategies on an explicit game with a budget).
/// expected, probability: see synth/stochastic.hpp (the stochastic human's objectives).
enum class Objective {
  minmax,
  coop,
  qual,
  regret,
  admissible,
  admissible_winning,
  best_effort,
  expected,
  probability
};
inline bool is_admissible(Objective o) {
  return o == Objective::admissible || o == Objective::admissible_winning ||
         o == Objective::best_effort;
}
inline bool is_stochastic(Objective o) {
  return o == Objective::expected || o == Objective::probability;
}
/// How the human acts: as an adversary (or helper, for coop), or with known probabilities.
enum class HumanModel { adversarial, stochastic };
/// automatic: `--engine auto`, a row picked per world (synth/engine_choice.hpp); runs
/// report the engine that ran.
enum class Engine { explicit_state, symbolic, automatic };
/// The symbolic engine's robot transition relation: one relation per ground robot operator
/// (partitioned) or one per distinct cost (monolithic). A performance choice only.
enum class TrMode { monolithic, partitioned };
/// fast: the regret objective's own algorithm (synth::RegretAlgorithm::fast).
enum class Algorithm { vi, dijkstra, cost_layered, fast };
/// See game/arena.hpp for the rules of each model.
enum class TurnModel { reactive, sequential, alternating };
/// The product states an engine solves on: the reachable product, or every (reachable
/// game state, DFA state) pair (the reference's iteration counts refer to the latter).
enum class ProductDomain { reachable, full };
/// The explicit engine's game storage: human responses generated per post-robot state and
/// no product built (compact), or the materialized game and product (graph: the oracle).
enum class ExplicitStore { compact, graph };
/// The symbolic engine's state-bit order (see game/symbolic_game.hpp).
enum class StateOrder { automatic, by_variable, interleaved };
/// The LTLf translator (see ltlf/translate.hpp).
enum class LtlfBackend { native, mona };
/// Whether the task's DFA accepts the empty trace (see ltlf/translate.hpp).
enum class EmptyTrace { reject, accept };

template <class E>
struct Entry {
  E value;
  const char* name;             ///< the canonical name (printed, and accepted)
  const char* alias = nullptr;  ///< another accepted spelling, if any
};

/// Table<E>::what names the setting in messages; Table<E>::entries lists every value.
template <class E>
struct Table;

template <>
struct Table<Objective> {
  static constexpr const char* what = "objective";
  static constexpr std::array<Entry<Objective>, 9> entries{
      {{Objective::minmax, "minmax", "min-max"},
       {Objective::coop, "coop", "cooperative"},
       {Objective::qual, "qual", "qualitative"},
       {Objective::regret, "regret"},
       {Objective::admissible, "admissible"},
       {Objective::admissible_winning, "admissible-winning", "admissible_winning"},
       {Objective::best_effort, "best-effort", "best_effort"},
       {Objective::expected, "expected"},
       {Objective::probability, "probability"}}};
};
template <>
struct Table<HumanModel> {
  static constexpr const char* what = "human model";
  static constexpr std::array<Entry<HumanModel>, 2> entries{
      {{HumanModel::adversarial, "adversarial"}, {HumanModel::stochastic, "stochastic"}}};
};
template <>
struct Table<Engine> {
  static constexpr const char* what = "engine";
  static constexpr std::array<Entry<Engine>, 3> entries{{{Engine::automatic, "auto"},
                                                         {Engine::explicit_state, "explicit"},
                                                         {Engine::symbolic, "symbolic"}}};
};
template <>
struct Table<TrMode> {
  static constexpr const char* what = "transition relation";
  static constexpr std::array<Entry<TrMode>, 2> entries{
      {{TrMode::monolithic, "monolithic"}, {TrMode::partitioned, "partitioned"}}};
};
template <>
struct Table<Algorithm> {
  static constexpr const char* what = "algorithm";
  static constexpr std::array<Entry<Algorithm>, 4> entries{
      {{Algorithm::vi, "vi", "value-iteration"},
       {Algorithm::dijkstra, "dijkstra"},
       {Algorithm::cost_layered, "cost-layered", "cost_layered"},
       {Algorithm::fast, "fast"}}};
};
template <>
struct Table<TurnModel> {
  static constexpr const char* what = "turn model";
  static constexpr std::array<Entry<TurnModel>, 3> entries{
      {{TurnModel::reactive, "reactive"},
       {TurnModel::sequential, "sequential"},
       {TurnModel::alternating, "alternating"}}};
};
template <>
struct Table<ProductDomain> {
  static constexpr const char* what = "product";
  static constexpr std::array<Entry<ProductDomain>, 2> entries{
      {{ProductDomain::reachable, "reachable"}, {ProductDomain::full, "full"}}};
};

template <>
struct Table<ExplicitStore> {
  static constexpr const char* what = "explicit store";
  static constexpr std::array<Entry<ExplicitStore>, 2> entries{
      {{ExplicitStore::compact, "compact"}, {ExplicitStore::graph, "graph"}}};
};
template <>
struct Table<StateOrder> {
  static constexpr const char* what = "state order";
  static constexpr std::array<Entry<StateOrder>, 3> entries{
      {{StateOrder::automatic, "automatic"},
       {StateOrder::by_variable, "by-variable"},
       {StateOrder::interleaved, "interleaved"}}};
};
template <>
struct Table<LtlfBackend> {
  static constexpr const char* what = "LTLf backend";
  static constexpr std::array<Entry<LtlfBackend>, 2> entries{
      {{LtlfBackend::native, "native"}, {LtlfBackend::mona, "mona"}}};
};
template <>
struct Table<EmptyTrace> {
  static constexpr const char* what = "empty trace";
  static constexpr std::array<Entry<EmptyTrace>, 2> entries{
      {{EmptyTrace::reject, "reject"}, {EmptyTrace::accept, "accept"}}};
};

/// The canonical name of a value.
template <class E>
const char* name(E value) {
  for (const auto& e : Table<E>::entries)
    if (e.value == value) return e.name;
  return "?";
}

/// The value named `text` (canonical name or alias, case-insensitive). Error(usage)
/// listing the names otherwise.
template <class E>
E parse(std::string_view text) {
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const auto& e : Table<E>::entries)
    if (lower == e.name || (e.alias && lower == e.alias)) return e.value;
  std::string names;
  for (const auto& e : Table<E>::entries)
    names += (names.empty() ? "" : ", ") + std::string(e.name);
  throw Error(ErrorKind::usage, "unknown " + std::string(Table<E>::what) + " '" +
                                    std::string(text) + "' (expected " + names + ")");
}

/// "a | b | c": every canonical name, for help texts.
template <class E>
std::string choices() {
  std::string out;
  for (const auto& e : Table<E>::entries) out += (out.empty() ? "" : " | ") + std::string(e.name);
  return out;
}

}  // namespace quasar::settings
