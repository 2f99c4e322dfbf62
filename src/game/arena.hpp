// quasar::game::Arena — the robot-vs-human game over a finite-domain task: who owns which
// operator, the turn model, the human-intervention bound and the labelling.
//
// Contract for the synth module (explicit and symbolic engines); the game module owns this
// header and may add to it.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/settings.hpp"
#include "pddl/task.hpp"

namespace quasar::game {

/// The turn models (names: common/settings.hpp).
///  reactive: robot action s -> t, then the human passes or applies one human operator
///   whose precondition holds in s and in t; its effects apply to t. (Default; the
///   reference's.)
///  sequential: as reactive, but the human precondition is checked in t only.
///  alternating: the robot acts alone, or (while k > 0) the human acts alone instead and k
///   decrements. The reference's bounded qualitative games (docs/semantics.md §2). The
///   human's precondition is checked in s and its effects apply to s; in the explicit graph
///   every robot choice lists the pass and all interventions (none where the robot has no
///   action), see reference_edges() in explicit_game.hpp for the reference's edge count.
using TurnModel = settings::TurnModel;

/// An atomic proposition of the task resolved to a fact of the task: var == value.
struct Proposition {
  std::string name;  ///< as written in the formula (or an alias)
  std::uint32_t var = 0;
  std::uint32_t value = 0;
};

/// Who got an action and why (one entry per action name with ground operators).
struct ActionOwner {
  std::string action;
  bool human = false;
  /// "declared in the domain's (:human-actions ...)", "name starts with 'human'",
  /// "named by the human rule", or "matches no human rule".
  std::string reason;
  std::uint32_t operators = 0;  ///< ground operators of the action
};

struct Arena {
  pddl::Task task;
  std::vector<ActionOwner> owners;       ///< in the order the actions' operators first appear
  std::vector<std::uint32_t> robot_ops;  ///< indices into task.operators
  std::vector<std::uint32_t> human_ops;  ///< indices into task.operators
  TurnModel turns = TurnModel::reactive;
  /// Human-intervention bound K: a counter in the state, decremented by every human move;
  /// no bound when empty (alternating requires one).
  std::optional<std::uint32_t> human_bound;

  /// Number of values per game-state variable: the task's variables, plus the counter
  /// (K + 1 values) when there is a human bound. Same layout as ExplicitGame::state_values.
  std::vector<std::uint32_t> state_domain_sizes() const;
  /// The initial game state (task initial values, plus k = K).
  std::vector<std::uint32_t> initial_state() const;
  /// Cost of robot operator `op` (index into task.operators).
  std::int64_t cost(std::uint32_t op) const { return task.operators.at(op).cost; }
};

/// Which operators belong to the human: an operator is the human's iff its action name
/// starts with one of `prefixes` or equals one of `names` (case-insensitive). Default: the
/// prefix "human".
struct HumanRule {
  std::vector<std::string> prefixes{"human"};
  std::vector<std::string> names;
  bool is_human(const std::string& action_name) const;
  /// Why is_human holds ("name starts with 'human'"), or "" when it does not.
  std::string reason(const std::string& action_name) const;
  bool is_default() const { return names.empty() && prefixes == std::vector<std::string>{"human"}; }
};

struct ArenaOptions {
  HumanRule human;
  TurnModel turns = TurnModel::reactive;
  std::optional<std::uint32_t> human_bound;
  /// Every robot operator costs 1 (the reference's plain min-max / cooperative games);
  /// the operators' own costs otherwise.
  bool unit_costs = false;
};

/// Splits the task's operators into robot and human ones and records the turn model. When
/// the domain declares its human actions (Task::declares_human) that declaration decides,
/// and a non-default options.human is Error(usage); otherwise a non-default rule's prefix
/// or name that matches no action is Error(usage) naming it. Adds to task.warnings when no operator
/// is the human's and when a human action has a cost (the game never charges the human).
/// Throws Error(usage) for the alternating model without a bound, and Error(input) when
/// the task has no robot operator.
Arena make_arena(pddl::Task task, const ArenaOptions& options = {});

/// settings::name / settings::parse for turn models.
inline const char* turn_model_name(TurnModel t) {
  return settings::name(t);
}
/// "reactive" | "sequential" | "alternating" (any case); throws Error(usage) otherwise.
inline TurnModel parse_turn_model(const std::string& s) {
  return settings::parse<TurnModel>(s);
}

// --- atomic propositions ----------------------------------------------------------------

/// Short names for atoms: alias -> atom spelling ("p01" -> "on(b0,l1)").
using AliasTable = std::map<std::string, std::string>;

/// Parses "NAME=ATOM" (as given to --alias); the name is lower-cased (aliases resolve
/// case-insensitively). Throws Error(usage) when malformed or when NAME is an LTLf keyword.
std::pair<std::string, std::string> parse_alias(const std::string& spec);
/// Error(usage) when `name` is empty, not a word of letters, digits, '_' and '.', or an
/// LTLf keyword or operator (true, ff, xor, U, WX, GF, ...):
/// a formula would read it as that, never as the alias.
void check_alias_name(const std::string& name);
/// parse_alias(spec) into `table`; Error(usage) when the table already has that name
/// (one source of aliases may define a name once; which source wins is the caller's rule).
void add_alias(AliasTable& table, const std::string& spec);

/// The reference's propositions: pIJ ≡ on(bI,lJ) for every atom on(bI,lJ) of the task
/// whose box and location numbers are single digits (the reference's parser reads one
/// digit each, REFERENCE-SEMANTICS.md §1.5).
AliasTable reference_aliases(const pddl::Task& task);

/// The canonical spelling of an atom: "on(b0,l1)"; a 0-ary atom is its predicate name.
std::string atom_name(const pddl::GroundAtom& atom);
/// "transit(b0,l0,l1)".
std::string operator_name(const pddl::Operator& op);

/// Resolves an atomic proposition written in a formula: an alias name, or a ground atom
/// spelled `on(b0,l1)`, `on(b0, l1)` or `(on b0 l1)` (case-insensitive). Throws
/// Error(input) naming the closest atoms / aliases when nothing matches.
Proposition resolve_proposition(const pddl::Task& task, const std::string& name,
                                const AliasTable& aliases = {});

/// A proposition that names no atom of the task but is still a well-formed ground atom
/// has a constant truth value: true for a static atom of :init, false for an atom of a
/// known predicate (same arity, existing objects) that no reachable state makes true
/// (e.g. on(b0,else)). nullopt when it is not such an atom (resolve_proposition's error).
std::optional<bool> constant_proposition(const pddl::Task& task, const std::string& name,
                                         const AliasTable& aliases = {});

/// True iff proposition p holds in game state `state` (task variables first).
inline bool holds(const Proposition& p, std::span<const std::uint32_t> state) {
  return state[p.var] == p.value;
}

/// The true ground atoms of a state (the state's label in the reference's sense is the
/// subset of these that a task mentions), as indices into task.atoms.
std::vector<std::uint32_t> true_atoms(const pddl::Task& task, std::span<const std::uint32_t> state);

}  // namespace quasar::game
