// Grounding: instantiate every action over the typed objects, evaluate static conditions
// (static predicates, type predicates, equality), expand quantifiers, bring preconditions
// into DNF (split into pairwise exclusive operators), resolve costs, simplify effects with
// PDDL's delete-then-add semantics, drop no-ops and (optionally) prune by relaxed
// reachability.
#include "pddl/ground.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace quasar::pddl::detail {

namespace {

using Clause = std::vector<int>;  // sorted literals
using Dnf = std::vector<Clause>;  // {} = false, {{}} = true

constexpr std::size_t kMaxClauses = 200000;

struct VecHash {
  std::size_t operator()(const std::vector<int>& v) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (int x : v) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
    return h;
  }
};

[[noreturn]] void fail_at(const std::string& file, int line, int column, const std::string& msg) {
  throw Error(ErrorKind::input, SourceLoc{file, line, column}, msg);
}

bool contradictory(const Clause& c) {
  for (std::size_t i = 1; i < c.size(); ++i)
    if ((c[i] ^ 1) == c[i - 1]) return true;  // sorted: atom*2 and atom*2+1 adjacent
  return false;
}

/// Merges two sorted clauses; false if the result is contradictory.
bool merge(const Clause& a, const Clause& b, Clause* out) {
  out->clear();
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(*out));
  out->erase(std::unique(out->begin(), out->end()), out->end());
  return !contradictory(*out);
}

bool subset(const Clause& a, const Clause& b) {  // a ⊆ b
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

void normalize(Dnf& d) {
  std::sort(d.begin(), d.end(), [](const Clause& a, const Clause& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  d.erase(std::unique(d.begin(), d.end()), d.end());
  if (d.empty() || d.size() > 2000) return;
  Dnf out;
  for (auto& c : d) {  // drop clauses subsumed by a smaller one
    bool sub = false;
    for (const auto& k : out)
      if (subset(k, c)) {
        sub = true;
        break;
      }
    if (!sub) out.push_back(std::move(c));
  }
  d = std::move(out);
}

bool is_true(const Dnf& d) {
  return d.size() == 1 && d[0].empty();
}

Dnf product(const Dnf& a, const Dnf& b) {
  if (is_true(a)) return b;
  if (is_true(b)) return a;
  Dnf out;
  Clause m;
  for (const auto& x : a)
    for (const auto& y : b)
      if (merge(x, y, &m)) out.push_back(m);
  if (out.size() > kMaxClauses)
    throw Error(ErrorKind::input, "condition too large: its DNF exceeds " +
                                      std::to_string(kMaxClauses) + " disjuncts");
  normalize(out);
  return out;
}

/// Rewrites a DNF so that its disjuncts are pairwise exclusive (same models), so that at
/// most one operator of a split action instance applies in any state.
Dnf make_disjoint(const Dnf& in) {
  Dnf out;
  for (const auto& c : in) {
    Dnf pieces{c};
    for (const auto& r : out) {
      Dnf next;
      for (const auto& p : pieces) {
        // p minus r: if p and r are exclusive, p stays whole.
        bool exclusive = false;
        for (int l : r)
          if (std::binary_search(p.begin(), p.end(), l ^ 1)) exclusive = true;
        if (exclusive) {
          next.push_back(p);
          continue;
        }
        Clause acc = p;
        for (int l : r) {
          if (std::binary_search(acc.begin(), acc.end(), l)) continue;
          Clause piece = acc;
          piece.insert(std::upper_bound(piece.begin(), piece.end(), l ^ 1), l ^ 1);
          next.push_back(piece);
          acc.insert(std::upper_bound(acc.begin(), acc.end(), l), l);
        }
      }
      pieces = std::move(next);
      if (pieces.size() > kMaxClauses)
        throw Error(ErrorKind::input, "precondition too large to split into exclusive operators");
    }
    out.insert(out.end(), pieces.begin(), pieces.end());
  }
  return out;
}

class Grounder {
 public:
  Grounder(const Domain& d, const Problem& p, const TranslateOptions& o) : d_(d), p_(p), opt_(o) {}

  GroundTask run();

 private:
  // The phases of run(), in order.
  std::vector<int> initial_atoms(GroundTask& gt);
  void prune_unreachable(std::vector<GOperator>& ops, std::vector<char>& keep_atom);
  void renumber(GroundTask& gt, std::vector<GOperator>& ops, const std::vector<char>& keep_atom,
                const std::vector<int>& init_ids);

  const Domain& d_;
  const Problem& p_;
  const TranslateOptions& opt_;
  std::vector<char> fluent_;                                   // per predicate
  std::unordered_set<std::vector<int>, VecHash> static_true_;  // {pred, args...}
  std::unordered_map<std::vector<int>, int, VecHash> atom_ids_;
  std::vector<std::pair<int, std::vector<int>>> atoms_;
  std::map<std::pair<int, std::vector<int>>, double> values_;  // function values after overrides
  std::vector<std::vector<int>> objects_of_type_cache_;
  std::vector<int> binding_;
  std::uint64_t polls_ = 0;             // deadline polls are counted, the clock read rarely
  std::string cost_inputs_;             // "weight = 3, …": the values the current cost used
  const NumExpr* cost_expr_ = nullptr;  // the last cost expression of the current operator
  const ActionDef* action_ = nullptr;

  int atom_id(int pred, const std::vector<int>& args) {
    std::vector<int> key;
    key.reserve(args.size() + 1);
    key.push_back(pred);
    key.insert(key.end(), args.begin(), args.end());
    auto it = atom_ids_.find(key);
    if (it != atom_ids_.end()) return it->second;
    int id = static_cast<int>(atoms_.size());
    atoms_.emplace_back(pred, args);
    atom_ids_.emplace(std::move(key), id);
    return id;
  }

  std::vector<int> objects_of(const TypeSpec& spec) const {
    std::vector<int> out;
    for (std::size_t i = 0; i < p_.objects.size(); ++i)
      if (object_has_type(d_, p_.objects[i].type, spec)) out.push_back(static_cast<int>(i));
    return out;
  }

  /// Objects a variable slot ranges over (cached per action; slots don't change types).
  const std::vector<int>& slot_objects(int slot) {
    if (slot_cache_.size() <= static_cast<std::size_t>(slot)) slot_cache_.resize(slot + 1);
    auto& c = slot_cache_[slot];
    if (!c) c = objects_of(action_slots()[slot].type);
    return *c;
  }
  std::vector<std::optional<std::vector<int>>> slot_cache_;

  int value_of(const Term& t) const { return t.var >= 0 ? binding_[t.var] : t.obj; }

  std::vector<int> args_of(const std::vector<Term>& ts) const {
    std::vector<int> a;
    a.reserve(ts.size());
    for (const auto& t : ts) a.push_back(value_of(t));
    return a;
  }

  bool static_holds(int pred, const std::vector<int>& args) const {
    std::vector<int> key;
    key.push_back(pred);
    key.insert(key.end(), args.begin(), args.end());
    return static_true_.count(key) != 0;
  }

  /// Whether a condition node is static and fully bound by the slots below `bound`.
  bool static_check(const Cond& c, bool* truth) const {
    bool positive = true;
    const Cond* n = &c;
    while (n->kind == Cond::Kind::neg) {
      positive = !positive;
      n = &n->kids[0];
    }
    bool v;
    if (n->kind == Cond::Kind::atom && !fluent_[n->pred])
      v = static_holds(n->pred, args_of(n->terms));
    else if (n->kind == Cond::Kind::type_atom)
      v = object_has_type(d_, p_.objects[value_of(n->terms[0])].type, {n->pred});
    else if (n->kind == Cond::Kind::equal)
      v = value_of(n->terms[0]) == value_of(n->terms[1]);
    else
      return false;
    *truth = v == positive;
    return true;
  }

  template <typename F>
  void for_each_tuple(const std::vector<int>& slots, std::size_t i, F&& f) {
    if (i == slots.size()) {
      f();
      return;
    }
    for (int o : slot_objects(slots[i])) {
      binding_[slots[i]] = o;
      for_each_tuple(slots, i + 1, f);
    }
  }

  const std::vector<Param>& action_slots() const {
    return action_ ? action_->slots : p_.goal_slots;
  }

  Dnf dnf(const Cond& c, bool positive) {
    using K = Cond::Kind;
    switch (c.kind) {
      case K::truth:
        return positive ? Dnf{Clause{}} : Dnf{};
      case K::neg:
        return dnf(c.kids[0], !positive);
      case K::conj:
      case K::disj: {
        bool is_product = (c.kind == K::conj) == positive;
        Dnf acc = is_product ? Dnf{Clause{}} : Dnf{};
        for (const auto& k : c.kids) {
          Dnf x = dnf(k, positive);
          if (is_product) {
            acc = product(acc, x);
            if (acc.empty()) return acc;
          } else {
            if (is_true(x)) return x;  // short-circuit: a true disjunct
            acc.insert(acc.end(), x.begin(), x.end());
            normalize(acc);
          }
        }
        return acc;
      }
      case K::imply: {
        // a -> b  ==  (not a) or b
        if (positive) {
          Dnf x = dnf(c.kids[0], false);
          if (is_true(x)) return x;
          Dnf y = dnf(c.kids[1], true);
          x.insert(x.end(), y.begin(), y.end());
          normalize(x);
          return x;
        }
        return product(dnf(c.kids[0], true), dnf(c.kids[1], false));
      }
      case K::forall:
      case K::exists: {
        bool is_product = (c.kind == K::forall) == positive;
        Dnf acc = is_product ? Dnf{Clause{}} : Dnf{};
        bool done = false;
        for_each_tuple(c.qvars, 0, [&] {
          if (done) return;
          Dnf x = dnf(c.kids[0], positive);
          if (is_product) {
            acc = product(acc, x);
            if (acc.empty()) done = true;
          } else if (is_true(x)) {
            acc = std::move(x);
            done = true;
          } else {
            acc.insert(acc.end(), x.begin(), x.end());
            normalize(acc);
          }
        });
        return acc;
      }
      case K::atom:
      case K::type_atom:
      case K::equal: {
        bool truth;
        if (static_check(c, &truth)) return truth == positive ? Dnf{Clause{}} : Dnf{};
        int a = atom_id(c.pred, args_of(c.terms));
        return Dnf{Clause{lit_of(a, !positive)}};
      }
    }
    return {};
  }

  std::string function_term(int f, const std::vector<int>& args) const {
    std::string s = d_.functions[f].name;
    if (!args.empty()) {
      s += '(';
      for (std::size_t i = 0; i < args.size(); ++i) {
        if (i) s += ',';
        s += p_.objects[args[i]].name;
      }
      s += ')';
    }
    return s;
  }

  // Cost expressions are evaluated exactly, as reduced fractions of 64-bit integers (a double
  // would round large weights and make sums wrong): every step is checked, and an overflow
  // or a non-integer cost is an input error naming the action and the expression.
  struct Exact {
    std::int64_t num = 0, den = 1;  // den > 0, gcd(num, den) = 1
  };

  std::string ground_action_name() const {
    std::string s = action_->name + "(";
    for (int i = 0; i < action_->num_params; ++i) {
      if (i) s += ',';
      s += p_.objects[binding_[i]].name;
    }
    return s + ")";
  }

  [[noreturn]] void cost_fail(const NumExpr& x, const std::string& what) {
    fail_at(d_.file, x.line, x.column,
            "the cost of '" + ground_action_name() + "' " + what +
                (cost_inputs_.empty() ? "" : " (with " + cost_inputs_ + ")"));
  }

  Exact make_exact(const NumExpr& x, __int128 num, __int128 den) {
    if (den < 0) num = -num, den = -den;
    __int128 a = num < 0 ? -num : num, b = den;
    while (b != 0) {
      const __int128 t = a % b;
      a = b;
      b = t;
    }
    if (a > 1) num /= a, den /= a;
    constexpr __int128 lo = std::numeric_limits<std::int64_t>::min();
    constexpr __int128 hi = std::numeric_limits<std::int64_t>::max();
    if (num < lo || num > hi || den > hi) cost_fail(x, "overflows 64-bit integers");
    return {static_cast<std::int64_t>(num), static_cast<std::int64_t>(den)};
  }

  /// A number from the files or the overrides, exactly (integers and binary fractions).
  Exact from_double(const NumExpr& x, double v) {
    if (!std::isfinite(v)) cost_fail(x, "uses a value that is not a finite number");
    int e = 0;
    const double m = std::frexp(v, &e);  // v = m * 2^e, 0.5 <= |m| < 1
    const auto mant = static_cast<std::int64_t>(std::ldexp(m, 53));
    e -= 53;  // v = mant * 2^e exactly
    if (e >= 0) {
      if (e > 70) cost_fail(x, "overflows 64-bit integers");  // |v| >= 2^123
      return make_exact(x, static_cast<__int128>(mant) << e, 1);
    }
    if (-e > 62) cost_fail(x, "uses the value " + std::to_string(v) + ", which is not exact");
    return make_exact(x, mant, static_cast<__int128>(1) << -e);
  }

  Exact eval(const NumExpr& x) {
    using K = NumExpr::Kind;
    switch (x.kind) {
      case K::number:
        return from_double(x, x.value);
      case K::function: {
        auto args = args_of(x.terms);
        auto it = values_.find({x.func, args});
        if (it == values_.end())
          fail_at(d_.file, x.line, x.column,
                  "function '" + function_term(x.func, args) +
                      "' has no value (used in the cost of '" + action_->name +
                      "'); set it in the problem's :init or override it with --set " +
                      function_term(x.func, args) + "=VALUE");
        std::ostringstream v;
        const double d = it->second;
        if (std::floor(d) == d && std::fabs(d) < 9.2e18)
          v << static_cast<std::int64_t>(d);  // integers in full, never as 5e+18
        else
          v << std::setprecision(17) << d;
        const std::string item = function_term(x.func, args) + " = " + v.str();
        if (cost_inputs_.find(item) == std::string::npos)
          cost_inputs_ += (cost_inputs_.empty() ? "" : ", ") + item;
        return from_double(x, it->second);
      }
      case K::add:
      case K::sub: {
        const Exact a = eval(x.kids[0]), b = eval(x.kids[1]);
        const __int128 l = static_cast<__int128>(a.num) * b.den;
        const __int128 r = static_cast<__int128>(b.num) * a.den;
        return make_exact(x, x.kind == K::add ? l + r : l - r,
                          static_cast<__int128>(a.den) * b.den);
      }
      case K::mul: {
        const Exact a = eval(x.kids[0]), b = eval(x.kids[1]);
        return make_exact(x, static_cast<__int128>(a.num) * b.num,
                          static_cast<__int128>(a.den) * b.den);
      }
      case K::div: {
        const Exact a = eval(x.kids[0]), b = eval(x.kids[1]);
        if (b.num == 0) fail_at(d_.file, x.line, x.column, "division by zero in a cost expression");
        return make_exact(x, static_cast<__int128>(a.num) * b.den,
                          static_cast<__int128>(a.den) * b.num);
      }
    }
    return {};
  }

  void effects(const Eff& e, const Clause& cond, std::vector<GEffect>& out, Exact& cost) {
    using K = Eff::Kind;
    switch (e.kind) {
      case K::conj:
        for (const auto& k : e.kids) effects(k, cond, out, cost);
        return;
      case K::forall:
        for_each_tuple(e.qvars, 0, [&] { effects(e.kids[0], cond, out, cost); });
        return;
      case K::when: {
        Clause m;
        for (const auto& c : dnf(e.cond, true))
          if (merge(cond, c, &m)) effects(e.kids[0], m, out, cost);
        return;
      }
      case K::add:
      case K::del:
        out.push_back({cond, atom_id(e.pred, args_of(e.terms)), e.kind == K::add});
        return;
      case K::cost:
        if (!cond.empty())
          fail_at(d_.file, e.line, e.column,
                  "the cost of action '" + action_->name +
                      "' depends on a fluent condition (a (when ...) around (increase (total-cost) "
                      "...) must be static)");
        {
          const Exact a = eval(e.amount);
          cost = make_exact(
              e.amount,
              static_cast<__int128>(cost.num) * a.den + static_cast<__int128>(a.num) * cost.den,
              static_cast<__int128>(cost.den) * a.den);
          cost_expr_ = &e.amount;
        }
        return;
    }
  }

  void parse_overrides();
  void instantiate(const ActionDef& a, std::vector<GOperator>& ops);
};

// An action whose schema changes no atom (only, perhaps, its cost) is a deliberate
// "wait" and is kept; instances that become no-ops only by simplification (transfer b l l)
// are dropped, as the reference's grounding does.
bool waits(const ActionDef& a) {
  std::vector<const Eff*> todo{&a.eff};
  while (!todo.empty()) {
    const Eff* e = todo.back();
    todo.pop_back();
    if (e->kind == Eff::Kind::add || e->kind == Eff::Kind::del) return false;
    for (const auto& k : e->kids) todo.push_back(&k);
  }
  return true;
}

void Grounder::parse_overrides() {
  for (const auto& [name, v] : opt_.numeric_defaults)
    for (std::size_t i = 0; i < d_.functions.size(); ++i)
      if (d_.functions[i].name == name && d_.functions[i].params.empty() &&
          static_cast<int>(i) != d_.total_cost)
        values_[{static_cast<int>(i), {}}] = v;
  for (const auto& [f_args, v] : p_.init_values) values_[f_args] = v;
  for (const auto& [key, v] : opt_.numeric_overrides) {
    std::string name = key, rest;
    auto paren = key.find('(');
    std::vector<int> args;
    if (paren != std::string::npos) {
      name = key.substr(0, paren);
      if (key.back() != ')')
        throw Error(ErrorKind::usage,
                    "malformed function term '" + key + "' in a numeric override");
      std::string inner = key.substr(paren + 1, key.size() - paren - 2);
      std::size_t start = 0;
      while (start <= inner.size() && !inner.empty()) {
        auto comma = inner.find(',', start);
        std::string obj =
            inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        int idx = -1;
        for (std::size_t i = 0; i < p_.objects.size(); ++i)
          if (p_.objects[i].name == obj) idx = static_cast<int>(i);
        if (idx < 0) {
          std::vector<std::string> names;
          for (const auto& o : p_.objects) names.push_back(o.name);
          throw Error(ErrorKind::usage, "unknown object '" + obj + "' in numeric override '" + key +
                                            "'" + suggestion(obj, names));
        }
        args.push_back(idx);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    }
    int f = -1;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < d_.functions.size(); ++i) {
      if (d_.functions[i].name == name) f = static_cast<int>(i);
      if (static_cast<int>(i) != d_.total_cost) names.push_back(d_.functions[i].name);
    }
    if (f < 0 || f == d_.total_cost)
      throw Error(ErrorKind::usage,
                  "numeric override of unknown function '" + name + "'" + suggestion(name, names));
    if (args.size() != d_.functions[f].params.size())
      throw Error(ErrorKind::usage, "numeric override '" + key + "': function '" + name +
                                        "' takes " + std::to_string(d_.functions[f].params.size()) +
                                        " arguments");
    values_[{f, args}] = v;
  }
}

void Grounder::instantiate(const ActionDef& a, std::vector<GOperator>& ops) {
  action_ = &a;
  slot_cache_.clear();
  binding_.assign(a.slots.size(), -1);
  // Static conjuncts at the top level of the precondition, checked as soon as their
  // parameters are bound (prunes the Cartesian product early).
  std::vector<std::vector<const Cond*>> checks(a.num_params);
  std::function<void(const Cond&)> collect = [&](const Cond& c) {
    if (c.kind == Cond::Kind::conj) {
      for (const auto& k : c.kids) collect(k);
      return;
    }
    const Cond* n = &c;
    while (n->kind == Cond::Kind::neg) n = &n->kids[0];
    bool is_static = (n->kind == Cond::Kind::atom && !fluent_[n->pred]) ||
                     n->kind == Cond::Kind::type_atom || n->kind == Cond::Kind::equal;
    if (!is_static) return;
    int last = -1;
    for (const auto& t : n->terms) last = std::max(last, t.var);
    if (last >= 0 && last < a.num_params) checks[last].push_back(&c);
  };
  collect(a.pre);
  std::vector<std::vector<int>> domains;
  for (int i = 0; i < a.num_params; ++i) domains.push_back(objects_of(a.slots[i].type));

  std::function<void(int)> rec = [&](int i) {
    if ((++polls_ & 0xfff) == 0) opt_.deadline.check("PDDL grounding");
    if (i == a.num_params) {
      Dnf pre = dnf(a.pre, true);
      if (pre.empty()) return;
      std::vector<GEffect> effs;
      Exact cost;
      cost_inputs_.clear();
      cost_expr_ = nullptr;
      effects(a.eff, {}, effs, cost);
      std::int64_t icost = 1;
      if (d_.uses_costs) {
        if (cost.den != 1 || cost.num < 0) {
          const std::string v = std::to_string(cost.num) +
                                (cost.den != 1 ? "/" + std::to_string(cost.den) : std::string());
          const std::string what = "is " + v + " (costs must be non-negative integers)";
          if (cost_expr_) cost_fail(*cost_expr_, what);
          fail_at(d_.file, a.line, a.column, "the cost of '" + ground_action_name() + "' " + what);
        }
        // INT64_MAX is +infinity in the engines: a cost must stay below it.
        if (cost.num >= std::numeric_limits<std::int64_t>::max() - 1)
          cost_fail(*cost_expr_, "overflows 64-bit integers");
        icost = cost.num;
      }
      if (pre.size() > 1) pre = make_disjoint(pre);
      std::vector<int> args(binding_.begin(), binding_.begin() + a.num_params);
      for (std::size_t k = 0; k < pre.size(); ++k) {
        GOperator op;
        op.action = static_cast<int>(&a - d_.actions.data());
        op.args = args;
        op.disjunct = static_cast<std::uint32_t>(k);
        op.disjuncts = static_cast<std::uint32_t>(pre.size());
        op.pre = pre[k];
        op.effects = effs;
        op.cost = icost;
        op.waits = waits(a);
        ops.push_back(std::move(op));
        if (ops.size() > opt_.max_operators)
          throw Error(ErrorKind::input,
                      "more than " + std::to_string(opt_.max_operators) + " ground operators");
      }
      return;
    }
    for (int o : domains[i]) {
      binding_[i] = o;
      bool ok = true;
      for (const Cond* c : checks[i]) {
        bool truth;
        if (static_check(*c, &truth) && !truth) {
          ok = false;
          break;
        }
      }
      if (ok) rec(i + 1);
    }
    binding_[i] = -1;
  };
  try {
    rec(0);
  } catch (const Error& e) {
    if (e.location() || e.kind() != ErrorKind::input) throw;
    // Size limits have no position of their own: point at the action being grounded.
    fail_at(d_.file, a.line, a.column, "action '" + a.name + "': " + e.message());
  }
  action_ = nullptr;
}

/// Simplifies an operator's effects given its precondition (PDDL: deletes first, then adds,
/// so an atom both deleted and added stays true). Returns false if it can never change the state.
bool simplify(GOperator& op) {
  const Clause& pre = op.pre;
  auto in_pre = [&](int lit) { return std::binary_search(pre.begin(), pre.end(), lit); };
  std::vector<GEffect> effs;
  for (auto& e : op.effects) {
    Clause cond;
    bool dead = false;
    for (int l : e.cond) {
      if (in_pre(l ^ 1)) dead = true;
      if (!in_pre(l)) cond.push_back(l);
    }
    if (dead) continue;
    effs.push_back({std::move(cond), e.atom, e.add});
  }
  std::sort(effs.begin(), effs.end());
  effs.erase(std::unique(effs.begin(), effs.end()), effs.end());
  // Add-after-delete: a delete has no effect when an add of the same atom fires too.
  std::vector<GEffect> out;
  for (const auto& e : effs) {
    if (e.add) {
      out.push_back(e);
      continue;
    }
    std::vector<const Clause*> adds;
    bool overridden = false;
    for (const auto& a : effs)
      if (a.add && a.atom == e.atom) {
        if (subset(a.cond, e.cond)) overridden = true;
        adds.push_back(&a.cond);
      }
    if (overridden) continue;
    Dnf conds{e.cond};
    for (const Clause* a : adds) {  // conjoin "not a" for every add of this atom
      Dnf next;
      for (const auto& c : conds) {
        bool already = false;
        for (int l : *a)
          if (std::binary_search(c.begin(), c.end(), l ^ 1)) already = true;
        if (already) {
          next.push_back(c);
          continue;
        }
        for (int l : *a) {
          if (std::binary_search(c.begin(), c.end(), l)) continue;
          Clause n = c;
          n.insert(std::upper_bound(n.begin(), n.end(), l ^ 1), l ^ 1);
          next.push_back(std::move(n));
        }
      }
      conds = std::move(next);
    }
    normalize(conds);
    for (auto& c : conds) out.push_back({std::move(c), e.atom, false});
  }
  // An add of an atom that already holds, or a delete of one that doesn't, changes nothing.
  std::erase_if(out, [&](const GEffect& e) {
    int same = lit_of(e.atom, !e.add);
    return in_pre(same) || std::binary_search(e.cond.begin(), e.cond.end(), same);
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  op.effects = std::move(out);
  return !op.effects.empty();
}

/// Marks the fluent predicates (those some action adds or deletes) and returns the initial
/// fluent atoms; initial atoms of static predicates go to gt.static_true.
std::vector<int> Grounder::initial_atoms(GroundTask& gt) {
  fluent_.assign(d_.predicates.size(), 0);
  std::function<void(const Eff&)> mark = [&](const Eff& e) {
    if (e.kind == Eff::Kind::add || e.kind == Eff::Kind::del) fluent_[e.pred] = 1;
    for (const auto& k : e.kids) mark(k);
  };
  for (const auto& a : d_.actions) mark(a.eff);
  std::vector<int> init_ids;
  for (const auto& [pred, args] : p_.init_atoms) {
    if (fluent_[pred]) {
      init_ids.push_back(atom_id(pred, args));
    } else {
      std::vector<int> key{pred};
      key.insert(key.end(), args.begin(), args.end());
      if (static_true_.insert(key).second) gt.static_true.emplace_back(pred, args);
    }
  }
  return init_ids;
}

/// Delete relaxation: an operator applies once its positive preconditions are reached; a
/// conditional add fires once its positive conditions are reached too. Keeps the reached
/// atoms (keep_atom, seeded with the initial ones) and the operators that can apply, with
/// unreachable atoms dropped from their clauses.
void Grounder::prune_unreachable(std::vector<GOperator>& ops, std::vector<char>& keep_atom) {
  bool changed = true;
  auto reached = [&](const Clause& c) {
    for (int l : c)
      if (!lit_negated(l) && !keep_atom[lit_atom(l)]) return false;
    return true;
  };
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < ops.size(); ++i) {
      if ((i & 0xffff) == 0) opt_.deadline.check("PDDL reachability analysis");
      if (!reached(ops[i].pre)) continue;
      for (const auto& e : ops[i].effects)
        if (e.add && !keep_atom[e.atom] && reached(e.cond)) {
          keep_atom[e.atom] = 1;
          changed = true;
        }
    }
  }
  std::vector<GOperator> out;
  for (auto& op : ops) {
    if (!reached(op.pre)) continue;
    Clause pre;
    for (int l : op.pre)
      if (keep_atom[lit_atom(l)]) pre.push_back(l);  // "not unreachable" is always true
    op.pre = std::move(pre);
    std::vector<GEffect> effs;
    for (auto& e : op.effects) {
      if (!reached(e.cond)) continue;
      if (!e.add && !keep_atom[e.atom]) continue;  // deleting a never-true atom
      Clause cond;
      for (int l : e.cond)
        if (keep_atom[lit_atom(l)]) cond.push_back(l);
      effs.push_back({std::move(cond), e.atom, e.add});
    }
    op.effects = std::move(effs);
    if (simplify(op) || opt_.keep_noop_operators || op.waits) out.push_back(std::move(op));
  }
  ops = std::move(out);
}

/// Canonical atom order (predicate declaration order, then arguments in object order) over
/// the kept atoms; operators, goal and initial state renumbered to it.
void Grounder::renumber(GroundTask& gt, std::vector<GOperator>& ops,
                        const std::vector<char>& keep_atom, const std::vector<int>& init_ids) {
  const std::size_t n = atoms_.size();
  std::vector<int> order;
  for (std::size_t i = 0; i < n; ++i)
    if (keep_atom[i]) order.push_back(static_cast<int>(i));
  std::sort(order.begin(), order.end(), [&](int x, int y) { return atoms_[x] < atoms_[y]; });
  std::vector<int> remap(n, -1);
  for (std::size_t k = 0; k < order.size(); ++k) {
    remap[order[k]] = static_cast<int>(k);
    gt.atoms.push_back(atoms_[order[k]]);
  }
  auto remap_clause = [&](Clause& c) {
    for (int& l : c) l = lit_of(remap[lit_atom(l)], lit_negated(l));
    std::sort(c.begin(), c.end());
  };
  for (auto& op : ops) {
    remap_clause(op.pre);
    for (auto& e : op.effects) {
      remap_clause(e.cond);
      e.atom = remap[e.atom];
    }
    std::sort(op.effects.begin(), op.effects.end());
  }
  Dnf goal;
  for (auto& c : gt.goal) {  // over kept atoms: a never-true atom is false
    Clause k;
    bool dead = false;
    for (int l : c) {
      if (remap[lit_atom(l)] >= 0)
        k.push_back(l);
      else if (!lit_negated(l))
        dead = true;
    }
    if (dead) continue;
    remap_clause(k);
    goal.push_back(std::move(k));
  }
  gt.goal = std::move(goal);
  for (int a : init_ids) gt.init.push_back(remap[a]);
  std::sort(gt.init.begin(), gt.init.end());
  gt.init.erase(std::unique(gt.init.begin(), gt.init.end()), gt.init.end());
}

GroundTask Grounder::run() {
  GroundTask gt;
  const std::vector<int> init_ids = initial_atoms(gt);
  parse_overrides();

  std::vector<GOperator> ops;
  for (const auto& a : d_.actions) instantiate(a, ops);
  if (p_.has_goal) {  // validate the goal's grounding (it is not part of the task)
    action_ = nullptr;
    slot_cache_.clear();
    binding_.assign(p_.goal_slots.size(), -1);
    gt.goal = dnf(p_.goal, true);
  }

  std::vector<GOperator> kept;
  for (auto& op : ops)
    if (simplify(op) || opt_.keep_noop_operators || op.waits) kept.push_back(std::move(op));
  ops = std::move(kept);

  std::vector<char> keep_atom(atoms_.size(), 0);
  for (int a : init_ids) keep_atom[a] = 1;
  if (opt_.reachability_pruning) {
    prune_unreachable(ops, keep_atom);
  } else {
    for (const auto& op : ops) {
      for (int l : op.pre) keep_atom[lit_atom(l)] = 1;
      for (const auto& e : op.effects) {
        keep_atom[e.atom] = 1;
        for (int l : e.cond) keep_atom[lit_atom(l)] = 1;
      }
    }
  }
  renumber(gt, ops, keep_atom, init_ids);
  gt.ops = std::move(ops);
  gt.has_goal = p_.has_goal;
  return gt;
}

}  // namespace

GroundTask ground(const Domain& d, const Problem& p, const TranslateOptions& options) {
  return Grounder(d, p, options).run();
}

std::string atom_name(const Domain& d, const Problem& p, int pred, const std::vector<int>& args) {
  std::string s = d.predicates[pred].name + "(";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i) s += ',';
    s += p.objects[args[i]].name;
  }
  return s + ")";
}

}  // namespace quasar::pddl::detail
