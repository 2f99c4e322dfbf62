// quasar::game::SymbolicGame — the product of an Arena with a DFA encoded in a dd::Manager.
//
// Encoding. Every finite-domain task variable v with domain size d gets ceil(log2 d) bits
// (value k = the binary code of k, MSB first; a domain of size 1 gets no bit); a human
// bound K adds a counter variable with domain 0..K (last); the DFA state gets
// ceil(log2 N) bits (state q = binary code of q). Invalid codes never occur in the
// reachable set, which restricts every result, so they need no special treatment and no
// "all-zero code" edges exist (REFERENCE-SEMANTICS.md §9.3). Every relation is built from
// the task's ground operators (preconditions and conditional effects as BDDs over the
// variables' bits); no state is enumerated.
//
// Copies of the state bits: x (current state s), t (after the robot's operator, t =
// eff_a(s)) and y (after the human's response, s'), plus z / zn for the DFA state (current
// / next; zn only for the forward image).
//
// Variable order (creation order, after the DFA's proposition variables, which the
// translator created first and which no relation here depends on): the DFA bits first,
// interleaved z0 zn0 z1 zn1 …, then for every state bit b (variables in task order, MSB
// first, the counter last) the three copies interleaved x_b t_b y_b. Interleaving keeps
// the frame conditions "t_b <-> x_b" and "y_b <-> t_b" linear in size. The state bits go
// variable by variable, or (StateOrder; automatic by the world's shape) with the bits of
// the variables of one domain size — the boxes' places — interleaved across them.
//
// Two forms of the relations (RelationForm):
//  * framed (default): an operator only constrains the variables it writes (its write set:
//    the variables of its effects; the counter for a bounded human). A robot relation of
//    write set W is R(x, t_W); the state after it is (x outside W, t_W). The human's
//    responses are grouped by write set M and composed with each robot write set W:
//    H_{W,M}(x, t_W, y_M) (reactive: pre_h holds in s and in t, y_M = eff_h(t); by default
//    conjoined with R_W, see HumanRestrict), and the
//    response state is (x outside W∪M, t on W\M, y_M). So the frame conditions "t = x",
//    "y = t" are never built, and a pre-image quantifies only the written bits. The same
//    successors as the full form, i.e. ∃ over the frame bits of the full relations (tested).
//  * full: the original construction, one R_a(x, t) per operator (every variable
//    constrained) and one monolithic H(x, t, y) — kept as the cross-check.
// The full relations (robot_relations(), human(), operator_relation()) are available in
// both forms (built on first use in the framed form).
//
// Full relations.
//  * robot: R_a(x, t) = pre_a(x) ∧ t = eff_a(x) per robot operator a (per_operator), or
//    OR-ed per distinct cost (per_cost). The counter is copied.
//  * human: H(x, t, y) = OR_h [valid_h ∧ y = eff_h(·)] over human operators h:
//      reactive:    pre_h(x) ∧ pre_h(t), y = eff_h(t);
//      sequential:  pre_h(t),            y = eff_h(t);
//      alternating: pre_h(x),            y = eff_h(x) (the human acts instead of the robot);
//    with a bound: counter > 0 and it decrements. The pass response is always y = t, so
//    the successors of (s, a) are {t} ∪ {y : H(s, t, y)} — each (s, a, h) has exactly one
//    successor and the human's choice is universally (or, cooperatively, existentially)
//    quantified over y.
//  * DFA: the step reads the successor's label: z' = δ(z, L(s')). dfa_step() is the
//    substitution z_j := F_j(z, x) (proposition (var == value) replaced by the BDD of that
//    equality over the x bits), so W(x, δ(z, L(x))) = vector_compose(W, dfa_step()).
//
// Reachable product: forward closure from (s0, z0) (counter = K), not expanding accepting
// product states — the same product the explicit engine builds. Also available: the
// reference's domain P = (game states reachable in the game alone) × (every DFA state),
// REFERENCE-SEMANTICS.md §5.1, on which the reference counted its iterations; values of the
// reachable product's states are the same on both, iteration counts may differ.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "common/settings.hpp"
#include "dd/dd.hpp"
#include "game/arena.hpp"
#include "ltlf/dfa.hpp"

namespace quasar::game {

/// partitioned: one robot relation per robot operator; monolithic: one per distinct cost.
using TrMode = settings::TrMode;

/// Which relations the game builds (see the header comment).
enum class RelationForm { framed, full };

/// Framed form: the human's responses as one part per human write set (split), one part
/// with the union of the write sets (merged), or (automatic) merged when there are four or
/// more parts, else whichever has fewer nodes, per robot write set.
enum class HumanParts { automatic, split, merged };

/// Order of the state bits (each bit's x, t, y copies stay adjacent): variable by variable
/// (MSB first, task order), or with the bits of variables of equal domain size (the boxes)
/// interleaved, so that relations comparing them ("destination free") stay small;
/// automatic interleaves a class of n such variables with d values iff d > 4n (many places,
/// few boxes; see bit_order()).
enum class StateOrder { automatic, by_variable, interleaved };

/// Framed form: the human part H_{W,M} of robot write set W is read only right after a
/// robot move of W — at (x, t_W) with R_W(x, t_W) (the pre-images reach it through R_W, the
/// forward image from a step already inside R_W). conjoin: H_{W,M} ∧ R_W, exactly the
/// responses that can follow such a move; simplify: H_{W,M} simplified against R_W
/// (Coudert–Madre restrict: equal on R_W, anything elsewhere; often fewer nodes); none: the
/// unrestricted part. Without the restriction the part also describes responses after
/// robot moves that do not exist, i.e. "destination free" for every arrangement of the
/// other boxes around every (x, t_W); with it, a move of W fixes most of the pair (the
/// robot's mode, the moved box), and the human step of many-box worlds got 4-5x cheaper
/// (docs/benchmarks.md, issue 18).
enum class HumanRestrict { conjoin, simplify, none };

struct SymbolicGameOptions {
  TrMode tr = TrMode::partitioned;
  RelationForm form = RelationForm::framed;
  HumanParts human_parts = HumanParts::automatic;
  StateOrder order = StateOrder::automatic;
  HumanRestrict human_restrict = HumanRestrict::conjoin;
};

/// Framed form: one human write set M composed with one robot write set W.
struct HumanPart {
  dd::Bdd rel;                        ///< H_{W,M}(x, t_W, y_M), restricted to R_W (HumanRestrict)
  std::vector<std::uint32_t> writes;  ///< M (state variables, ascending)
  dd::VarSet y_bits;                  ///< y copies of M's bits (quantified by a pre-image)
  /// Renames a set over x into the response state (x outside W∪M, t on W\M, y on M).
  dd::Permutation x_to_succ;
  /// Forward image: bits not in the response state (quantified), and the renaming back to x.
  dd::VarSet image_quant;
  dd::Permutation succ_to_x;
};

/// Framed form: the relations of one robot write set W.
struct FramedGroup {
  std::vector<std::uint32_t> writes;  ///< W (state variables, ascending)
  dd::VarSet t_bits;                  ///< t copies of W's bits
  dd::Permutation x_to_t;             ///< x_W -> t_W: a set over x read at the robot successor
  dd::VarSet x_bits;                  ///< x copies of W's bits (forward image of the pass)
  dd::Permutation t_to_x;             ///< t_W -> x_W
  std::vector<HumanPart> human;       ///< one per human write set (empty: no human move)
  dd::Bdd robot;                      ///< OR of the group's robot relations R(x, t_W)
};

/// Framed form: a robot relation R(x, t_W) of one write-set group.
struct FramedRelation {
  dd::Bdd rel;
  std::uint32_t group = 0;  ///< index into framed_groups()
  std::int64_t cost = 1;
  std::vector<std::uint32_t> ops;  ///< task operator indices OR-ed into rel, ascending
};

struct RobotRelation {
  dd::Bdd rel;  ///< R(x, t)
  std::int64_t cost = 1;
  std::vector<std::uint32_t> ops;  ///< task operator indices OR-ed into rel, ascending
};

/// A full kernel assignment (indexed by Var). std::vector<bool> is not contiguous, so a
/// plain array backs the span the kernel's eval takes.
class Assignment {
 public:
  explicit Assignment(std::size_t n) : data_(new bool[n > 0 ? n : 1]()), size_(n) {}
  bool& operator[](std::size_t i) { return data_[i]; }
  std::span<const bool> span() const { return {data_.get(), size_}; }

 private:
  std::unique_ptr<bool[]> data_;
  std::size_t size_;
};

class SymbolicGame {
 public:
  /// Encodes arena × dfa in dfa.manager(). props: one per DFA proposition (matched by
  /// name). Throws Error(usage) for a missing proposition or an arena without a bound in
  /// the alternating model; kernel limits (deadline, node limit) propagate as Error.
  SymbolicGame(const Arena& arena, const ltlf::Dfa& dfa, std::span<const Proposition> props,
               TrMode tr, const Deadline& deadline = {});
  SymbolicGame(const Arena& arena, const ltlf::Dfa& dfa, std::span<const Proposition> props,
               const SymbolicGameOptions& options, const Deadline& deadline = {});

  dd::Manager& manager() const { return *mgr_; }
  const Arena& arena() const { return *arena_; }
  const ltlf::Dfa& dfa() const { return *dfa_; }

  // --- encoding
  /// Game-state variables: task variables, plus the counter when bounded.
  std::uint32_t num_state_vars() const { return std::uint32_t(domain_.size()); }
  std::uint32_t num_state_bits() const { return std::uint32_t(x_.size()); }
  std::uint32_t num_dfa_bits() const { return std::uint32_t(z_.size()); }
  const std::vector<dd::Var>& x_vars() const { return x_; }
  const std::vector<dd::Var>& t_vars() const { return t_; }
  const std::vector<dd::Var>& y_vars() const { return y_; }
  const std::vector<dd::Var>& z_vars() const { return z_; }
  const dd::VarSet& x_set() const { return x_set_; }
  const dd::VarSet& t_set() const { return t_set_; }
  const dd::VarSet& y_set() const { return y_set_; }
  const dd::VarSet& z_set() const { return z_set_; }
  /// x <-> t and x <-> y swaps (renamings).
  const dd::Permutation& swap_xt() const { return swap_xt_; }
  const dd::Permutation& swap_xy() const { return swap_xy_; }
  /// z_j := F_j(z, x): the DFA step on the label of the state in x.
  const dd::Substitution& dfa_step() const { return dfa_step_; }
  /// Δ(z, x, zn): zn = δ(z, L(x)), and the z <-> zn swap — for forward images.
  const dd::Bdd& dfa_relation() const { return dfa_rel_; }
  const dd::Permutation& swap_zzn() const { return swap_zzn_; }

  /// A kernel assignment (indexed by Var, size num_vars()) with x = state (game-state
  /// values: task variables, then the counter if bounded), z = dfa_state, t = t_state if
  /// given; all other variables false.
  Assignment assignment(std::span<const std::uint32_t> state, std::uint32_t dfa_state,
                        std::span<const std::uint32_t> t_state = {}) const;
  /// The x cube of a game state.
  dd::Bdd state_cube(std::span<const std::uint32_t> state) const;

  // --- relations and sets
  RelationForm form() const { return form_; }
  TrMode tr() const { return tr_; }
  /// Full relations (built on first use in the framed form).
  const std::vector<RobotRelation>& robot_relations() const;
  /// R_a(x, t) of one robot operator (index into task.operators); per_operator or not.
  const dd::Bdd& operator_relation(std::uint32_t op) const;
  /// OR of all robot relations.
  const dd::Bdd& robot_any() const;
  const dd::Bdd& human() const;
  /// Framed relations (built in the framed form only; empty in the full form).
  const std::vector<FramedGroup>& framed_groups() const { return groups_; }
  const std::vector<FramedRelation>& framed_relations() const { return framed_; }
  /// The framed group of a robot operator (framed form only).
  std::uint32_t group_of(std::uint32_t op) const;
  /// Dense index of a game-state variable's copy bits.
  std::uint32_t first_bit(std::uint32_t var) const { return first_bit_.at(var); }
  std::uint32_t num_bits(std::uint32_t var) const { return num_bits_.at(var); }
  /// (x, z) of the initial product state.
  const dd::Bdd& initial() const { return initial_; }
  /// Accepting DFA states (over z).
  const dd::Bdd& accepting() const { return accepting_; }
  /// Reachable product states (over x, z), accepting ones included (but not expanded).
  const dd::Bdd& reachable() const { return reachable_; }
  /// Game states reachable from s0 in the game alone (over x; every state expanded).
  /// Computed on first use.
  const dd::Bdd& game_reachable(const Deadline& deadline = {});
  /// The reference's product domain P = reachable game states × every DFA state
  /// (REFERENCE-SEMANTICS.md §5.1), over x, z. Computed on first use.
  const dd::Bdd& reference_domain(const Deadline& deadline = {});
  /// Robot successor t = eff_a(s) if a is enabled at s, by the relation (not by re-running
  /// the task semantics), else nullopt.
  std::optional<std::vector<std::uint32_t>> robot_successor(std::span<const std::uint32_t> state,
                                                            std::uint32_t op) const;

  /// Number of states of a set over (x, z) / game states (∃z) of it.
  double count_product_states(const dd::Bdd& set) const;
  double count_game_states(const dd::Bdd& set) const;
  double num_product_states() const { return count_product_states(reachable_); }
  double num_game_states() const { return count_game_states(reachable_); }
  /// Nodes of the relations the solver uses (framed: robot and human parts; full: R, H).
  std::size_t relation_nodes() const;
  /// Breadth-first layers of the forward reachability (for reports).
  std::uint32_t reach_layers() const { return reach_layers_; }
  /// Wall microseconds of building the relations / the reachable product (for reports).
  std::uint64_t relations_us() const { return relations_us_; }
  std::uint64_t reach_us() const { return reach_us_; }
  /// CPU microseconds per construction phase (dfa, robot_relations, human_parts,
  /// human_merge, reach), for the engine statistics.
  const std::map<std::string, std::uint64_t>& phase_cpu_us() const { return phase_cpu_us_; }

 private:
  enum class Copy { x, t, y };
  /// Which copy holds each state variable's value (indexed by state variable).
  using View = std::vector<Copy>;
  const std::vector<dd::Var>& copy_vars(Copy c) const;
  /// Dense state-bit indices in variable-creation order.
  std::vector<std::uint32_t> bit_order(StateOrder order) const;
  View uniform(Copy c) const { return View(domain_.size(), c); }
  /// put(bit variable, bit) for each bit of `value` of state variable `var` in the copy
  /// `vars`, most significant first: the one place that fixes how values are encoded.
  template <class Put>
  void put_bits(const std::vector<dd::Var>& vars, std::uint32_t var, std::uint32_t value,
                Put put) const {
    const std::uint32_t n = num_bits_[var];
    for (std::uint32_t i = 0; i < n; ++i)
      put(vars[first_bit_[var] + i], ((value >> (n - 1 - i)) & 1u) != 0);
  }
  dd::Bdd eq(Copy c, std::uint32_t var, std::uint32_t value) const;
  dd::Bdd literal(const View& v, const pddl::Literal& l) const;
  dd::Bdd conjunction(const View& v, std::span<const pddl::Literal> lits) const;
  dd::Bdd same(Copy from, Copy to, std::uint32_t var) const;
  /// `to` copy of variable v = its value after op applied to the state `from`.
  dd::Bdd effect_on(const View& from, Copy to, const pddl::Operator& op, std::uint32_t v,
                    bool decrement) const;
  /// to = eff_op(from), every variable (counter included) constrained.
  dd::Bdd effect_relation(Copy from, Copy to, const pddl::Operator& op, bool decrement) const;
  /// State variables op writes (its effects' variables; the counter when it decrements).
  std::vector<std::uint32_t> write_set(const pddl::Operator& op, bool decrement) const;
  /// Bits of `vars` in copy c.
  std::vector<dd::Var> bits_of(Copy c, std::span<const std::uint32_t> vars) const;
  dd::Bdd dfa_code(const std::vector<dd::Var>& bits, std::uint32_t q) const;
  void build_dfa(std::span<const Proposition> props);
  void build_full_relations(const Deadline& deadline) const;
  void build_framed_relations(const Deadline& deadline);
  /// Robot relations R(x, t_W) and their write-set groups (framed form).
  void build_framed_robot(const Deadline& deadline);
  /// One human part per human write set (the keys of `ops`) for group g.
  void build_human_parts(
      FramedGroup& g, const std::map<std::vector<std::uint32_t>, std::vector<std::uint32_t>>& ops,
      const Deadline& deadline);
  /// Replaces g's parts by one with the union of their write sets (HumanParts).
  void merge_human_parts(FramedGroup& g);
  /// The human operator's precondition(s), read in x and/or base per the turn model.
  dd::Bdd human_pre(const View& base, const pddl::Operator& op) const;
  /// Everything of a human part but its relation (permutations, quantified bits).
  void finish_part(const FramedGroup& g, const View& base, HumanPart& part) const;
  /// Successor game states (over x, old DFA state kept) of the expandable set `from`.
  dd::Bdd successors(const dd::Bdd& from) const;
  void build_reachable(const Deadline& deadline);

  TrMode tr_;
  RelationForm form_;
  HumanParts human_parts_;
  HumanRestrict human_restrict_;
  dd::Manager* mgr_;
  const Arena* arena_;
  const ltlf::Dfa* dfa_;
  std::vector<std::uint32_t> domain_;     ///< per state variable: domain size
  std::vector<std::uint32_t> first_bit_;  ///< per state variable: first bit index
  std::vector<std::uint32_t> num_bits_;   ///< per state variable
  std::vector<dd::Var> x_, t_, y_, z_, zn_;
  dd::VarSet x_set_, t_set_, y_set_, z_set_, xt_set_;
  dd::Permutation swap_xt_, swap_xy_, swap_zzn_;
  dd::Substitution dfa_step_;
  dd::Bdd dfa_rel_;  ///< Δ(z, x, zn)
  // Full relations: built on first use in the framed form (hence mutable).
  mutable bool full_built_ = false;
  mutable std::vector<RobotRelation> relations_;
  mutable std::vector<dd::Bdd> op_rel_;  ///< per task operator (invalid for non-robot ones)
  mutable dd::Bdd robot_any_, human_;
  std::vector<FramedGroup> groups_;
  std::vector<FramedRelation> framed_;
  std::vector<std::uint32_t> op_group_;  ///< per task operator (framed form)
  /// Framed form: R_a(x, t_W) per task operator, built on the first robot_successor query.
  mutable std::vector<dd::Bdd> successor_rel_;
  dd::Bdd initial_, accepting_, reachable_, game_reachable_, reference_domain_;
  std::uint32_t reach_layers_ = 0;
  std::uint64_t relations_us_ = 0, reach_us_ = 0;
  std::map<std::string, std::uint64_t> phase_cpu_us_;
};

}  // namespace quasar::game
