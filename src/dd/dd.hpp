// quasar::dd — the decision-diagram kernel: BDDs with complement edges and ADDs with
// 64-bit integer leaves plus +infinity, in one Manager object (no globals; several
// managers may coexist in a process).
//
// This header is the contract the rest of quasar (ltlf, game, synth, bench) is written
// against. Its owner may add to it freely and change private parts; changing or removing a
// public declaration means updating every caller.
//
// Variables: a Var is a dense index 0..num_vars()-1, a name that never changes. Its
// position in the variable order is its level (0 = top): a new variable starts at the
// bottom, so without reordering level_of(v) == v (var 0 is the top). reorder() (Rudell's
// sifting), set_order() and automatic sifting (Options::auto_reorder, off by default)
// move variables between levels; every handle keeps its function. Code that walks a graph
// (top_var, high, low) sees variables top-down in *level* order: compare level_of(), not
// Var indices, when the order matters.
//
// Errors: every misuse (handles of two managers mixed, an empty handle, a variable out of
// range) throws quasar::Error(ErrorKind::usage); reaching the node limit throws
// Error(ErrorKind::node_limit) and leaves the manager usable; a passed deadline throws
// Error(ErrorKind::time_limit), likewise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "common/limits.hpp"

namespace quasar::dd {

using Var = std::uint32_t;

/// ADD leaf values: 64-bit integers; kInf is +infinity (games need it).
using Value = std::int64_t;
inline constexpr Value kInf = std::numeric_limits<Value>::max();

class Manager;

/// BDD handle. Copy = new reference (cheap). Default-constructed = empty (invalid).
class Bdd {
 public:
  Bdd() = default;
  Bdd(const Bdd& other);
  Bdd(Bdd&& other) noexcept;
  Bdd& operator=(const Bdd& other);
  Bdd& operator=(Bdd&& other) noexcept;
  ~Bdd();

  bool valid() const noexcept { return mgr_ != nullptr; }
  Manager* manager() const noexcept { return mgr_; }
  bool is_true() const;
  bool is_false() const;
  bool is_const() const;
  /// Top variable (throws on a constant).
  Var top_var() const;
  /// Cofactors with respect to top_var() (throws on a constant).
  Bdd high() const;
  Bdd low() const;

  Bdd operator!() const;
  /// Same as operator!; `~a | b` compiles without g++'s -Wparentheses warning that
  /// `!a | b` triggers.
  Bdd operator~() const { return !*this; }
  Bdd operator&(const Bdd& g) const;
  Bdd operator|(const Bdd& g) const;
  Bdd operator^(const Bdd& g) const;
  Bdd& operator&=(const Bdd& g);
  Bdd& operator|=(const Bdd& g);
  Bdd& operator^=(const Bdd& g);
  Bdd xnor(const Bdd& g) const;
  Bdd implies(const Bdd& g) const;
  /// Canonical: equal functions of one manager are equal handles (O(1)).
  bool operator==(const Bdd& g) const noexcept { return mgr_ == g.mgr_ && edge_ == g.edge_; }
  bool operator!=(const Bdd& g) const noexcept { return !(*this == g); }
  /// A value unique to the function within its manager (for hashing).
  std::uint64_t id() const noexcept { return edge_; }

 private:
  friend class Manager;
  Bdd(Manager* m, std::uint32_t e);  // takes a new reference
  Manager* mgr_ = nullptr;
  std::uint32_t edge_ = 0;
};

/// ADD handle (integer leaves, +infinity allowed). Same handle rules as Bdd.
class Add {
 public:
  Add() = default;
  Add(const Add& other);
  Add(Add&& other) noexcept;
  Add& operator=(const Add& other);
  Add& operator=(Add&& other) noexcept;
  ~Add();

  bool valid() const noexcept { return mgr_ != nullptr; }
  Manager* manager() const noexcept { return mgr_; }
  bool is_const() const;
  /// Leaf value of a constant ADD (throws otherwise).
  Value value() const;
  Var top_var() const;
  Add high() const;
  Add low() const;

  Add operator+(const Add& g) const;  // inf + x = inf
  Add operator-(const Add& g) const;  // inf - finite = inf; x - inf throws usage
  Add operator*(const Add& g) const;  // inf * 0 = 0, inf * positive = inf
  bool operator==(const Add& g) const noexcept { return mgr_ == g.mgr_ && node_ == g.node_; }
  bool operator!=(const Add& g) const noexcept { return !(*this == g); }
  std::uint64_t id() const noexcept { return node_; }

 private:
  friend class Manager;
  Add(Manager* m, std::uint32_t n);
  Manager* mgr_ = nullptr;
  std::uint32_t node_ = 0;
};

Add min(const Add& f, const Add& g);
Add max(const Add& f, const Add& g);

/// Binary ADD operators, passed as a tag. div: floor(a / b) for b > 0 (inf / finite = inf;
/// b <= 0 or b = inf is a usage error), for fixed-point arithmetic on integer leaves.
enum class AddOp { plus, minus, times, min, max, div };
/// Comparisons that threshold an ADD into a BDD: {x : f(x) OP k}.
enum class Cmp { lt, le, eq, ne, ge, gt };

/// A set of variables, interned by the manager (cheap to copy; shares cache entries).
class VarSet {
 public:
  VarSet() = default;
  const std::vector<Var>& vars() const noexcept { return vars_; }
  std::uint32_t id() const noexcept { return id_; }

 private:
  friend class Manager;
  std::vector<Var> vars_;  // sorted, unique
  std::uint32_t id_ = 0;
  Bdd cube_;
};

/// Simultaneous substitution var -> BDD (vector compose), interned by the manager.
class Substitution {
 public:
  Substitution() = default;
  std::uint32_t id() const noexcept { return id_; }

 private:
  friend class Manager;
  std::vector<Bdd> map_;  // indexed by Var; invalid = identity
  std::uint32_t id_ = 0;
  const Manager* mgr_ = nullptr;
};

/// Variable renaming var -> var (must be injective), interned by the manager.
class Permutation {
 public:
  Permutation() = default;
  std::uint32_t id() const noexcept { return id_; }

 private:
  friend class Manager;
  std::vector<Var> map_;  // indexed by Var
  std::uint32_t id_ = 0;
  const Manager* mgr_ = nullptr;
};

struct Stats {
  std::uint64_t nodes_created = 0;  ///< nodes ever made (BDD + ADD)
  std::uint64_t live_nodes = 0;     ///< = allocated_nodes (exactly the live ones right after gc())
  std::uint64_t peak_live_nodes = 0;  ///< peak of allocated_nodes
  std::uint64_t allocated_nodes = 0;  ///< slots in use in the node store, dead or alive
  std::uint64_t gc_count = 0;
  double gc_seconds = 0.0;  ///< CPU seconds spent collecting
  std::uint64_t cache_lookups = 0;
  std::uint64_t cache_hits = 0;
  double cache_hit_rate() const {
    return cache_lookups ? double(cache_hits) / double(cache_lookups) : 0.0;
  }
  std::size_t bytes_per_node = 0;
  std::uint64_t node_limit = 0;           ///< 0 = none
  std::uint64_t reorder_count = 0;        ///< reorderings (sifting or set_order), all kinds
  std::uint64_t reorder_auto_count = 0;   ///< of which automatic
  std::uint64_t reorder_swaps = 0;        ///< adjacent-level swaps
  double reorder_seconds = 0.0;           ///< CPU seconds spent reordering (its GCs included)
  std::uint64_t reorder_last_before = 0;  ///< internal nodes before the last reordering
  std::uint64_t reorder_last_after = 0;   ///< and after it
};

struct Options {
  std::size_t initial_nodes = std::size_t{1} << 16;  ///< grows geometrically
  std::size_t cache_entries = std::size_t{1} << 18;  ///< grows with the node store
  std::uint64_t node_limit = 0;                      ///< 0 = unlimited
  /// Automatic sifting when the live nodes reach reorder_threshold: looked at (after a
  /// collection) at the start of an operation at most every quarter store of allocations,
  /// and when an operation would grow the store (it unwinds, sifts and restarts, as BuDDy
  /// does). The next threshold is twice the live nodes after sifting. Off by default
  /// (docs/benchmarks.md: it does not pay on our benchmarks).
  bool auto_reorder = false;
  std::uint64_t reorder_threshold = std::uint64_t{1} << 16;
  /// Sifting stops moving a variable in one direction once the nodes exceed max_growth x
  /// the size when that variable's sifting started.
  double max_growth = 1.2;
};

/// Owns every node. All handles (Bdd, Add, VarSet, Substitution, Permutation) must be
/// destroyed before their Manager. Not thread-safe: one thread per manager.
/// Interned substitutions keep their BDDs alive for the manager's lifetime.
class Manager {
 public:
  explicit Manager(Options options = {});
  ~Manager();
  Manager(const Manager&) = delete;
  Manager& operator=(const Manager&) = delete;

  // --- variables
  Var new_var();
  std::vector<Var> new_vars(std::size_t n);
  std::size_t num_vars() const;

  // --- BDD constants and literals
  Bdd bdd_true();
  Bdd bdd_false();
  Bdd var(Var v);
  Bdd nvar(Var v);
  /// Conjunction of literals: vars[i] if values[i] else !vars[i].
  Bdd cube(std::span<const Var> vars, std::span<const bool> values);
  /// std::vector<bool> does not convert to std::span<const bool>; these overloads take it.
  Bdd cube(std::span<const Var> vars, const std::vector<bool>& values);
  Bdd ite(const Bdd& f, const Bdd& g, const Bdd& h);

  // --- quantification and relational product
  VarSet var_set(std::span<const Var> vars);
  Bdd exists(const Bdd& f, const VarSet& vs);
  Bdd forall(const Bdd& f, const VarSet& vs);
  /// exists vs . (f & g), without building f & g.
  Bdd and_exists(const Bdd& f, const Bdd& g, const VarSet& vs);

  // --- cofactors, composition, renaming
  Bdd restrict(const Bdd& f, Var v, bool value);
  /// A function equal to f wherever `care` holds and free elsewhere (Coudert–Madre
  /// restrict), usually with fewer nodes: for sets only ever read inside `care`.
  Bdd simplify(const Bdd& f, const Bdd& care);
  /// Cofactor by a cube (a conjunction of literals).
  Bdd cofactor(const Bdd& f, const Bdd& cube);
  Bdd compose(const Bdd& f, Var v, const Bdd& g);
  Substitution substitution(std::span<const std::pair<Var, Bdd>> map);
  Bdd vector_compose(const Bdd& f, const Substitution& s);
  /// Variables not in `map` stay themselves; sources and targets must each be distinct.
  /// permute is the simultaneous substitution v -> var(map[v]) (so it is well defined even
  /// if a target also occurs unmapped in f; for a true renaming keep targets out of f).
  Permutation permutation(std::span<const std::pair<Var, Var>> map);
  Bdd permute(const Bdd& f, const Permutation& p);

  // --- inspection
  std::vector<Var> support(const Bdd& f);
  /// Internal BDD nodes (the constant terminal is not counted, as in BuDDy's
  /// bdd_nodecount; with complement edges f and !f have the same count).
  std::size_t node_count(const Bdd& f);
  std::size_t node_count(std::span<const Bdd> roots);  ///< shared nodes counted once
  /// Number of satisfying assignments over `nvars` variables (f's support must be among
  /// the first nvars variables... or any nvars ≥ |support|: counts over 2^nvars).
  double sat_count(const Bdd& f, std::size_t nvars);
  /// One satisfying assignment of the support variables: (var, value) pairs, or nullopt
  /// for false.
  std::optional<std::vector<std::pair<Var, bool>>> pick_cube(const Bdd& f);
  /// One full minterm over `vars` (which must contain f's support).
  std::optional<std::vector<bool>> pick_minterm(const Bdd& f, std::span<const Var> vars);
  /// Calls fn for each cube of f's disjoint cover (paths to true); values per var:
  /// 0, 1, or -1 (don't care), indexed like `vars` (which must contain the support).
  void for_each_cube(const Bdd& f, std::span<const Var> vars,
                     const std::function<void(std::span<const std::int8_t>)>& fn);
  /// Calls fn for each full assignment over `vars` satisfying f.
  void for_each_minterm(const Bdd& f, std::span<const Var> vars,
                        const std::function<void(std::span<const bool>)>& fn);
  /// Value of f at an assignment indexed by Var (size ≥ num_vars()).
  bool eval(const Bdd& f, std::span<const bool> assignment);
  bool eval(const Bdd& f, const std::vector<bool>& assignment);
  /// Graphviz DOT of the shared graph of roots; names[v] labels variable v if given.
  std::string to_dot(std::span<const Bdd> roots, std::span<const std::string> names = {});

  // --- ADD
  Add add_const(Value v);
  Add add_inf() { return add_const(kInf); }
  /// ADD that is `then_value` where f holds and `else_value` elsewhere (0/1 and 0/inf forms).
  Add add_from_bdd(const Bdd& f, Value then_value = 1, Value else_value = 0);
  Add apply(AddOp op, const Add& f, const Add& g);
  /// if c then t else e.
  Add ite(const Bdd& c, const Add& t, const Add& e);
  /// Abstract vs with min, max or plus (plus: inf absorbs).
  Add abstract(AddOp op, const Add& f, const VarSet& vs);
  /// abstract(op, ite(c, f, none), vs) with none = inf for min and 0 for max, without
  /// building the ite (the ADD counterpart of and_exists). op must be min or max.
  Add and_abstract(AddOp op, const Bdd& c, const Add& f, const VarSet& vs);
  /// {x : f(x) cmp k}; infinity compares above every finite k.
  Bdd threshold(const Add& f, Cmp cmp, Value k);
  /// {x : f(x) < inf}.
  Bdd finite(const Add& f) { return threshold(f, Cmp::lt, kInf); }
  Add restrict(const Add& f, Var v, bool value);
  /// An ADD equal to f wherever `care` holds and free elsewhere (see the BDD simplify).
  Add simplify(const Add& f, const Bdd& care);
  Add vector_compose(const Add& f, const Substitution& s);
  Add permute(const Add& f, const Permutation& p);
  /// The distinct leaf values of f, sorted ascending (kInf last if present).
  std::vector<Value> leaves(const Add& f);
  Value eval(const Add& f, std::span<const bool> assignment);
  Value eval(const Add& f, const std::vector<bool>& assignment);
  /// ADD nodes including the leaves (a constant ADD has node_count 1).
  std::size_t node_count(const Add& f);

  // --- variable order and dynamic reordering
  /// Level of v in the current order (0 = top).
  std::uint32_t level_of(Var v) const;
  /// The variable at `level`.
  Var var_at_level(std::uint32_t level) const;
  /// The variables from the top level down (order()[level_of(v)] == v).
  std::vector<Var> order() const;
  /// Sifts every variable now (Rudell; largest levels first, max_growth bound). Collects
  /// first; clears the operation cache. Stops early, with a valid order, at the deadline.
  void reorder();
  /// Moves the variables into `order` (a permutation of all variables, top first) by
  /// adjacent swaps.
  void set_order(std::span<const Var> order);
  /// Switches automatic sifting on or off; threshold != 0 sets the live-node trigger.
  void set_auto_reorder(bool on, std::uint64_t threshold = 0);
  void set_max_growth(double growth);

  // --- memory, limits, statistics
  /// Collect now (normally automatic: at the start of an operation when the store is 7/8
  /// full, and on reaching the node limit, after which the operation is retried once).
  /// Nodes never move, so ids stay valid while a handle holds them.
  void gc();
  void set_node_limit(std::uint64_t limit);  ///< 0 = unlimited
  void set_deadline(Deadline d);
  Stats stats() const;

 private:
  friend class Bdd;
  friend class Add;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quasar::dd
