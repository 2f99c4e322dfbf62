// Internal to the game module: ground operators compiled for fast explicit search — a
// Fast-Downward-style successor generator (decision tree over positive precondition
// literals) plus flat precondition/effect arrays — and a packed, hashed state store.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "pddl/task.hpp"

namespace quasar::game::detail {

/// Flat form of a set of operators: applicability tests and successor computation.
class CompiledOps {
 public:
  /// `ops` are indices into task.operators; `domain` the number of values per variable
  /// (at least the task's variables; extra trailing variables are never referenced).
  CompiledOps(const pddl::Task& task, std::span<const std::uint32_t> ops,
              std::span<const std::uint32_t> domain);

  /// Appends to `out` (in ascending operator index) every operator applicable in `state`.
  void applicable(std::span<const std::uint32_t> state, std::vector<std::uint32_t>& out) const;
  /// Does the full precondition of operator `op` (a task index) hold in `state`?
  bool holds(std::uint32_t op, std::span<const std::uint32_t> state) const;
  /// out := result of applying `op` to `state` (conditions read `state`); out.size() must
  /// equal state.size() and must not alias it.
  void apply(std::uint32_t op, std::span<const std::uint32_t> state,
             std::span<std::uint32_t> out) const;

 private:
  struct Lit {
    std::uint32_t var, value;
    bool positive;
  };
  struct Eff {
    std::uint32_t cond_begin, cond_end;  // into cond_
    std::uint32_t var, value;
  };
  struct Node {
    std::uint32_t var;        // switch variable, or kLeaf
    std::uint32_t imm_begin;  // immediate ops in node_ops_
    std::uint32_t imm_end;
    std::uint32_t child_begin;  // children_[child_begin + value], kNone = empty
    std::uint32_t dontcare;     // node index or kNone
  };
  static constexpr std::uint32_t kNone = 0xffffffffu;

  std::uint32_t build(std::vector<std::uint32_t> local_ops, std::uint32_t var_from,
                      std::span<const std::uint32_t> domain);
  void visit(std::uint32_t node, std::span<const std::uint32_t> state,
             std::vector<std::uint32_t>& out) const;
  bool holds_local(std::uint32_t local, std::span<const std::uint32_t> state) const;

  std::vector<std::uint32_t> task_index_;  // local -> task operator index
  std::vector<std::uint32_t> local_of_;    // task operator index -> local (kNone if absent)
  std::vector<std::uint32_t> pre_begin_;   // local -> into pre_
  std::vector<Lit> pre_;
  std::vector<std::uint32_t> eff_begin_;
  std::vector<Eff> eff_;
  std::vector<Lit> cond_;
  // Positive precondition literals per local op, sorted by var (for building the tree).
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> pos_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> node_ops_;
  std::vector<std::uint32_t> children_;
  std::uint32_t root_ = kNone;
};

/// Packed states (bit fields, no field straddles a 64-bit word) with an open-addressing
/// hash index. Ids are dense, in insertion order.
class StateStore {
 public:
  explicit StateStore(std::span<const std::uint32_t> domain);
  /// Returns the id of `values`, inserting it if new (`inserted` tells which).
  std::uint32_t intern(std::span<const std::uint32_t> values, bool& inserted);
  std::uint32_t size() const { return count_; }
  std::uint32_t words_per_state() const { return words_; }
  std::uint32_t bits_per_state() const { return bits_; }
  std::size_t memory_bytes() const {
    return packed_.capacity() * sizeof(std::uint64_t) + slots_.capacity() * sizeof(std::uint32_t);
  }

 private:
  std::uint64_t hash(const std::uint64_t* w) const;
  void grow();

  std::vector<std::uint32_t> word_of_, shift_;
  std::uint32_t words_ = 1, bits_ = 0;
  std::vector<std::uint64_t> packed_;
  std::vector<std::uint32_t> slots_;  // id + 1, 0 = empty
  std::uint32_t count_ = 0;
  std::vector<std::uint64_t> scratch_;
};

}  // namespace quasar::game::detail
