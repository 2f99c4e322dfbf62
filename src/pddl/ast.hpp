// Internal to quasar_pddl: the s-expression reader and the checked, name-resolved
// representation of a domain and a problem that the grounder consumes.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/text.hpp"
#include "pddl/pddl.hpp"

namespace quasar::pddl::detail {

/// A parenthesised list or a symbol (lower-cased); line/column of its first character.
/// Destruction is iterative, so no input can overflow the stack while a tree is freed.
struct SExpr {
  bool is_list = false;
  std::string text;  ///< symbol text (empty for lists)
  std::vector<SExpr> items;
  int line = 0;
  int column = 0;

  SExpr() = default;
  SExpr(const SExpr&) = default;
  SExpr(SExpr&&) noexcept = default;
  SExpr& operator=(const SExpr&) = default;
  SExpr& operator=(SExpr&&) noexcept = default;
  ~SExpr();
};

/// Reads one file's text as a sequence of top-level s-expressions. Throws Error(input) at
/// the '(' that opens level kMaxNesting + 1.
std::vector<SExpr> read_sexprs(const std::string& text, const std::string& file);

using quasar::edit_distance;  // common/text.hpp
/// " (did you mean 'x'?)" for the closest candidate if close enough, else "".
std::string suggestion(const std::string& name, const std::vector<std::string>& candidates);

/// A union of declared types (several only with `either`).
using TypeSpec = std::vector<int>;

struct TypeDef {
  std::string name;
  int parent = -1;  ///< -1 only for "object"
};

struct Param {
  std::string name;  ///< with the leading '?'
  TypeSpec type;
};

struct PredicateDef {
  std::string name;
  std::vector<Param> params;
  int line = 0, column = 0;
};

struct FunctionDef {
  std::string name;
  std::vector<Param> params;
};

struct ObjectDef {
  std::string name;
  TypeSpec type;
  bool constant = false;
  int line = 0, column = 0;
};

/// A variable slot (>= 0) of the enclosing action/formula, or an object index.
struct Term {
  int var = -1;
  int obj = -1;
};

struct Cond {
  enum class Kind { truth, conj, disj, neg, imply, atom, type_atom, equal, forall, exists };
  Kind kind = Kind::truth;
  std::vector<Cond> kids;
  int pred = -1;  ///< predicate index (atom) or type index (type_atom)
  std::vector<Term> terms;
  std::vector<int> qvars;  ///< variable slots bound by a quantifier
  int line = 0, column = 0;
};

struct NumExpr {
  enum class Kind { number, function, add, sub, mul, div };
  Kind kind = Kind::number;
  double value = 0;
  int func = -1;
  std::vector<Term> terms;
  std::vector<NumExpr> kids;
  int line = 0, column = 0;
};

struct Eff {
  enum class Kind { conj, forall, when, add, del, cost };
  Kind kind = Kind::conj;
  std::vector<Eff> kids;
  Cond cond;  ///< for `when`
  int pred = -1;
  std::vector<Term> terms;
  std::vector<int> qvars;
  NumExpr amount;  ///< for cost
  int line = 0, column = 0;
};

struct ActionDef {
  std::string name;
  int num_params = 0;        ///< slots [0, num_params) are the parameters
  std::vector<Param> slots;  ///< every variable slot: parameters, then quantified
  Cond pre;
  Eff eff;
  int line = 0, column = 0;
};

struct Domain {
  std::string name;
  std::string file;
  std::vector<TypeDef> types;  ///< types[0] = object
  std::vector<PredicateDef> predicates;
  std::vector<FunctionDef> functions;
  std::vector<ObjectDef> constants;
  std::vector<ActionDef> actions;
  bool uses_costs = false;  ///< :action-costs declared or an increase effect present
  int total_cost = -1;      ///< function index of total-cost, if declared
  /// Action indices named by the (:human-actions ...) section; `declares_human` iff present.
  bool declares_human = false;
  std::vector<int> human_actions;
  /// Other names a problem may give in (:domain NAME) without a warning, from the
  /// domain's `; quasar-also-named: NAME ...` comment lines (see docs/formats.md).
  std::vector<std::string> also_named;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::string file;
  std::vector<ObjectDef> objects;  ///< domain constants first, then problem objects
  std::vector<std::pair<int, std::vector<int>>> init_atoms;
  std::map<std::pair<int, std::vector<int>>, double> init_values;  ///< function values
  bool has_goal = false;
  Cond goal;
  std::vector<Param> goal_slots;
};

Domain parse_domain(const std::string& text, const std::string& file);
/// `facts`: extra ground atoms for :init (TranslateOptions::facts); each must be a
/// well-typed atom of a static predicate (else Error(usage) naming the fact).
Problem parse_problem(const std::string& text, const std::string& file, const Domain& domain,
                      const std::vector<std::string>& facts = {});

/// True iff predicate `pred` occurs in no add or delete effect of any action.
bool is_static_predicate(const Domain& d, int pred);

/// True iff type `t` is `ancestor` or a descendant of it.
bool is_subtype(const Domain& d, int t, int ancestor);
/// True iff an object declared with `spec` belongs to some type of `target`.
bool object_has_type(const Domain& d, const TypeSpec& spec, const TypeSpec& target);

}  // namespace quasar::pddl::detail
