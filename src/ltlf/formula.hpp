// quasar::ltlf formulas: a hash-consed AST owned by a FormulaStore (no globals; a formula
// is a small handle valid only with the store that made it).
//
// Every constructor returns the canonical simplified form, so structurally equal formulas
// are equal handles (O(1) comparison) and cheap identities are applied once, at build time:
//   * ∧/∨ are n-ary, flattened, sorted by handle, deduplicated; true/false absorbed;
//     a ∧ !a = false, a ∨ !a = true; one operand = that operand;
//   * !!a = a, !true = false; a -> b is stored as !a | b;
//   * xor / <-> are binary with sorted operands and constant folding (a ^ a = false, …);
//   * temporal identities valid at every position of a finite non-empty trace:
//     X false = false, N true = true, F/G of a constant = the constant, FF a = F a,
//     GG a = G a, a U true = true, a U false = false, false U b = b, true U b = F b,
//     a U a = a, and the duals for R, W, M.
// (X true is NOT simplified: with a strong next it means "not the last position".)
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace quasar::ltlf {

enum class Kind : std::uint8_t {
  ff,
  tt,
  ap,
  not_,
  and_,
  or_,
  xor_,
  equiv,
  next,            ///< X a: strong next (there is a next position and a holds there)
  weak_next,       ///< N a (also WX a): weak next (last position, or a holds at the next one)
  finally,         ///< F a
  globally,        ///< G a
  until,           ///< a U b
  release,         ///< a R b  = !(!a U !b)
  weak_until,      ///< a W b  = (a U b) | G a
  strong_release,  ///< a M b = b U (a & b)
};

/// Handle to a formula of one FormulaStore.
struct Formula {
  std::uint32_t id = 0;
  friend bool operator==(Formula a, Formula b) { return a.id == b.id; }
  friend bool operator!=(Formula a, Formula b) { return a.id != b.id; }
  friend bool operator<(Formula a, Formula b) { return a.id < b.id; }
};

class FormulaStore {
 public:
  FormulaStore();

  // --- constructors (canonical simplified form)
  Formula tt() const { return Formula{1}; }
  Formula ff() const { return Formula{0}; }
  Formula ap(std::string_view name);
  Formula not_(Formula a);
  Formula and_(std::vector<Formula> ops);
  Formula or_(std::vector<Formula> ops);
  Formula and_(Formula a, Formula b) { return and_(std::vector<Formula>{a, b}); }
  Formula or_(Formula a, Formula b) { return or_(std::vector<Formula>{a, b}); }
  Formula implies(Formula a, Formula b) { return or_(not_(a), b); }
  Formula xor_(Formula a, Formula b);
  Formula equiv(Formula a, Formula b);
  Formula next(Formula a);
  Formula weak_next(Formula a);
  Formula finally(Formula a);
  Formula globally(Formula a);
  Formula until(Formula a, Formula b);
  Formula release(Formula a, Formula b);
  Formula weak_until(Formula a, Formula b);
  Formula strong_release(Formula a, Formula b);
  /// Generic constructor by kind (operands as for the specific constructors).
  Formula make(Kind k, std::vector<Formula> ops);

  // --- inspection
  Kind kind(Formula f) const { return nodes_.at(f.id).kind; }
  const std::vector<Formula>& children(Formula f) const { return nodes_.at(f.id).kids; }
  Formula child(Formula f, std::size_t i) const { return nodes_.at(f.id).kids.at(i); }
  /// Index of the proposition of an ap node in props() (throws on other kinds).
  std::uint32_t ap_index(Formula f) const;
  /// Every proposition ever created in this store, by index.
  const std::vector<std::string>& props() const { return props_; }
  /// The propositions occurring in f, sorted by name.
  std::vector<std::string> propositions(Formula f) const;
  /// Number of distinct subformulas of f (DAG size).
  std::size_t dag_size(Formula f) const;
  std::size_t size() const { return nodes_.size(); }

  /// Prints f in the syntax parse() reads; parse(to_string(f)) == f.
  std::string to_string(Formula f) const;

 private:
  struct Node {
    Kind kind;
    std::uint32_t ap = 0;
    std::vector<Formula> kids;
  };
  struct KeyHash {
    std::size_t operator()(const std::string& s) const { return std::hash<std::string>{}(s); }
  };
  Formula intern(Kind k, std::uint32_t ap, std::vector<Formula> kids);
  Formula nary(Kind k, std::vector<Formula> ops);
  bool is_negation_of(Formula a, Formula b) const;
  void print(Formula f, std::string& out, int parent_prec) const;

  std::vector<Node> nodes_;
  std::unordered_map<std::string, Formula, KeyHash> table_;
  std::vector<std::string> props_;
  std::unordered_map<std::string, std::uint32_t> prop_index_;
};

/// A finite trace: letter i lists the truth value of every proposition of the store by
/// index (letters may be shorter than props(): missing propositions are false).
using Trace = std::vector<std::vector<bool>>;

/// Direct recursive LTLf semantics: does the suffix of `trace` from `pos` satisfy f?
/// Requires pos < trace.size() (LTLf traces are non-empty). Exponential-free: memoized.
bool evaluate(const FormulaStore& store, Formula f, const Trace& trace, std::size_t pos = 0);

}  // namespace quasar::ltlf
