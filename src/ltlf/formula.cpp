#include "ltlf/formula.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include "common/error.hpp"

namespace quasar::ltlf {

namespace {

// Printing precedences (higher binds tighter); see parser.hpp for the grammar.
constexpr int kPrecEquiv = 1;
constexpr int kPrecOr = 3;
constexpr int kPrecXor = 4;
constexpr int kPrecAnd = 5;
constexpr int kPrecBinTemporal = 6;
constexpr int kPrecUnary = 7;
constexpr int kPrecAtom = 8;

bool is_ident_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.';
}

}  // namespace

bool is_plain_ap_name(std::string_view name);

// A name can be printed bare iff the lexer would read it back as this proposition.
bool is_plain_ap_name(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!is_ident_char(c)) return false;
  static const char* const kKeywords[] = {"true", "false", "tt", "ff", "0",  "1", "xor",
                                          "U",    "R",     "V",  "W",  "WX", "M"};
  for (const char* k : kKeywords)
    if (name == k) return false;
  if (std::all_of(name.begin(), name.end(),
                  [](char c) { return c == 'F' || c == 'G' || c == 'X' || c == 'N'; }))
    return false;
  return true;
}

FormulaStore::FormulaStore() {
  nodes_.push_back(Node{Kind::ff, 0, {}});
  nodes_.push_back(Node{Kind::tt, 0, {}});
}

Formula FormulaStore::intern(Kind k, std::uint32_t ap, std::vector<Formula> kids) {
  std::string key;
  key.reserve(5 + 4 * kids.size());
  key.push_back(static_cast<char>(k));
  auto put = [&key](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) key.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  put(ap);
  for (Formula f : kids) put(f.id);
  auto it = table_.find(key);
  if (it != table_.end()) return it->second;
  Formula f{static_cast<std::uint32_t>(nodes_.size())};
  nodes_.push_back(Node{k, ap, std::move(kids)});
  table_.emplace(std::move(key), f);
  return f;
}

Formula FormulaStore::ap(std::string_view name) {
  std::string n(name);
  auto it = prop_index_.find(n);
  std::uint32_t idx;
  if (it == prop_index_.end()) {
    idx = static_cast<std::uint32_t>(props_.size());
    props_.push_back(n);
    prop_index_.emplace(n, idx);
  } else {
    idx = it->second;
  }
  return intern(Kind::ap, idx, {});
}

std::uint32_t FormulaStore::ap_index(Formula f) const {
  const Node& n = nodes_.at(f.id);
  if (n.kind != Kind::ap) throw Error(ErrorKind::usage, "ltlf: ap_index of a non-proposition");
  return n.ap;
}

bool FormulaStore::is_negation_of(Formula a, Formula b) const {
  return (kind(a) == Kind::not_ && child(a, 0) == b) || (kind(b) == Kind::not_ && child(b, 0) == a);
}

Formula FormulaStore::not_(Formula a) {
  switch (kind(a)) {
    case Kind::tt:
      return ff();
    case Kind::ff:
      return tt();
    case Kind::not_:
      return child(a, 0);
    default:
      return intern(Kind::not_, 0, {a});
  }
}

Formula FormulaStore::nary(Kind k, std::vector<Formula> ops) {
  const bool is_and = k == Kind::and_;
  const Formula absorbing = is_and ? ff() : tt();
  const Formula neutral = is_and ? tt() : ff();
  std::vector<Formula> flat;
  flat.reserve(ops.size());
  for (Formula f : ops) {
    if (f == absorbing) return absorbing;
    if (f == neutral) continue;
    if (kind(f) == k) {
      for (Formula g : children(f)) flat.push_back(g);
    } else {
      flat.push_back(f);
    }
  }
  std::sort(flat.begin(), flat.end());
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  if (flat.empty()) return neutral;
  if (flat.size() == 1) return flat[0];
  // a & !a = false, a | !a = true: a negation "!x" sorts after x (made later), so look x up.
  std::set<std::uint32_t> present;
  for (Formula f : flat) present.insert(f.id);
  for (Formula f : flat)
    if (kind(f) == Kind::not_ && present.count(child(f, 0).id)) return absorbing;
  return intern(k, 0, std::move(flat));
}

Formula FormulaStore::and_(std::vector<Formula> ops) {
  return nary(Kind::and_, std::move(ops));
}
Formula FormulaStore::or_(std::vector<Formula> ops) {
  return nary(Kind::or_, std::move(ops));
}

Formula FormulaStore::xor_(Formula a, Formula b) {
  if (a == b) return ff();
  if (is_negation_of(a, b)) return tt();
  if (a == ff()) return b;
  if (b == ff()) return a;
  if (a == tt()) return not_(b);
  if (b == tt()) return not_(a);
  if (b < a) std::swap(a, b);
  return intern(Kind::xor_, 0, {a, b});
}

Formula FormulaStore::equiv(Formula a, Formula b) {
  if (a == b) return tt();
  if (is_negation_of(a, b)) return ff();
  if (a == tt()) return b;
  if (b == tt()) return a;
  if (a == ff()) return not_(b);
  if (b == ff()) return not_(a);
  if (b < a) std::swap(a, b);
  return intern(Kind::equiv, 0, {a, b});
}

Formula FormulaStore::next(Formula a) {
  if (a == ff()) return ff();
  return intern(Kind::next, 0, {a});
}

Formula FormulaStore::weak_next(Formula a) {
  if (a == tt()) return tt();
  return intern(Kind::weak_next, 0, {a});
}

Formula FormulaStore::finally(Formula a) {
  if (a == tt() || a == ff()) return a;
  if (kind(a) == Kind::finally) return a;
  return intern(Kind::finally, 0, {a});
}

Formula FormulaStore::globally(Formula a) {
  if (a == tt() || a == ff()) return a;
  if (kind(a) == Kind::globally) return a;
  return intern(Kind::globally, 0, {a});
}

Formula FormulaStore::until(Formula a, Formula b) {
  if (b == tt() || b == ff() || a == ff() || a == b) return b;
  if (a == tt()) return finally(b);
  return intern(Kind::until, 0, {a, b});
}

Formula FormulaStore::release(Formula a, Formula b) {
  if (b == tt() || b == ff() || a == tt() || a == b) return b;
  if (a == ff()) return globally(b);
  return intern(Kind::release, 0, {a, b});
}

Formula FormulaStore::weak_until(Formula a, Formula b) {
  if (b == tt() || a == tt()) return tt();
  if (a == ff() || a == b) return b;
  if (b == ff()) return globally(a);
  return intern(Kind::weak_until, 0, {a, b});
}

Formula FormulaStore::strong_release(Formula a, Formula b) {
  if (b == ff() || a == ff()) return ff();
  if (a == tt() || a == b) return b;
  if (b == tt()) return finally(a);
  return intern(Kind::strong_release, 0, {a, b});
}

Formula FormulaStore::make(Kind k, std::vector<Formula> ops) {
  auto need = [&](std::size_t n) {
    if (ops.size() != n) throw Error(ErrorKind::usage, "ltlf: wrong number of operands");
  };
  switch (k) {
    case Kind::ff:
      return ff();
    case Kind::tt:
      return tt();
    case Kind::ap:
      throw Error(ErrorKind::usage, "ltlf: make(ap) needs a name; use ap()");
    case Kind::not_:
      need(1);
      return not_(ops[0]);
    case Kind::and_:
      return and_(std::move(ops));
    case Kind::or_:
      return or_(std::move(ops));
    case Kind::xor_:
      need(2);
      return xor_(ops[0], ops[1]);
    case Kind::equiv:
      need(2);
      return equiv(ops[0], ops[1]);
    case Kind::next:
      need(1);
      return next(ops[0]);
    case Kind::weak_next:
      need(1);
      return weak_next(ops[0]);
    case Kind::finally:
      need(1);
      return finally(ops[0]);
    case Kind::globally:
      need(1);
      return globally(ops[0]);
    case Kind::until:
      need(2);
      return until(ops[0], ops[1]);
    case Kind::release:
      need(2);
      return release(ops[0], ops[1]);
    case Kind::weak_until:
      need(2);
      return weak_until(ops[0], ops[1]);
    case Kind::strong_release:
      need(2);
      return strong_release(ops[0], ops[1]);
  }
  throw Error(ErrorKind::internal, "ltlf: unknown kind");
}

std::vector<std::string> FormulaStore::propositions(Formula f) const {
  std::vector<char> seen(nodes_.size(), 0);
  std::set<std::string> names;
  std::vector<Formula> stack{f};
  while (!stack.empty()) {
    Formula g = stack.back();
    stack.pop_back();
    if (seen[g.id]) continue;
    seen[g.id] = 1;
    if (kind(g) == Kind::ap) names.insert(props_[nodes_[g.id].ap]);
    for (Formula c : children(g)) stack.push_back(c);
  }
  return {names.begin(), names.end()};
}

std::size_t FormulaStore::dag_size(Formula f) const {
  std::vector<char> seen(nodes_.size(), 0);
  std::size_t n = 0;
  std::vector<Formula> stack{f};
  while (!stack.empty()) {
    Formula g = stack.back();
    stack.pop_back();
    if (seen[g.id]) continue;
    seen[g.id] = 1;
    ++n;
    for (Formula c : children(g)) stack.push_back(c);
  }
  return n;
}

void FormulaStore::print(Formula f, std::string& out, int parent_prec) const {
  const Node& n = nodes_.at(f.id);
  auto open = [&](int prec) {
    if (prec < parent_prec) out += '(';
  };
  auto close = [&](int prec) {
    if (prec < parent_prec) out += ')';
  };
  auto unary = [&](const char* op) {
    open(kPrecUnary);
    out += op;
    // "X p" needs a space so that it does not lex as the proposition "Xp".
    if (op[0] != '!') out += ' ';
    print(n.kids[0], out, kPrecUnary);
    close(kPrecUnary);
  };
  auto binary = [&](const char* op, int prec) {
    open(prec);
    print(n.kids[0], out, prec + 1);
    out += op;
    print(n.kids[1], out, prec + 1);
    close(prec);
  };
  auto nary_print = [&](const char* op, int prec) {
    open(prec);
    for (std::size_t i = 0; i < n.kids.size(); ++i) {
      if (i) out += op;
      print(n.kids[i], out, prec + 1);
    }
    close(prec);
  };
  switch (n.kind) {
    case Kind::ff:
      out += "false";
      return;
    case Kind::tt:
      out += "true";
      return;
    case Kind::ap: {
      const std::string& name = props_[n.ap];
      if (is_plain_ap_name(name)) {
        out += name;
      } else {
        out += '"';
        for (char c : name) {
          if (c == '"' || c == '\\') out += '\\';
          out += c;
        }
        out += '"';
      }
      (void)kPrecAtom;
      return;
    }
    case Kind::not_:
      unary("!");
      return;
    case Kind::next:
      unary("X");
      return;
    case Kind::weak_next:
      unary("N");
      return;
    case Kind::finally:
      unary("F");
      return;
    case Kind::globally:
      unary("G");
      return;
    case Kind::and_:
      nary_print(" & ", kPrecAnd);
      return;
    case Kind::or_:
      nary_print(" | ", kPrecOr);
      return;
    case Kind::xor_:
      binary(" ^ ", kPrecXor);
      return;
    case Kind::equiv:
      binary(" <-> ", kPrecEquiv);
      return;
    case Kind::until:
      binary(" U ", kPrecBinTemporal);
      return;
    case Kind::release:
      binary(" R ", kPrecBinTemporal);
      return;
    case Kind::weak_until:
      binary(" W ", kPrecBinTemporal);
      return;
    case Kind::strong_release:
      binary(" M ", kPrecBinTemporal);
      return;
  }
}

std::string FormulaStore::to_string(Formula f) const {
  std::string out;
  print(f, out, 0);
  return out;
}

namespace {

// Memoized evaluation of every subformula at every position (positions from the end, so the
// recursion on X/U/… only looks at already computed later positions).
class Evaluator {
 public:
  Evaluator(const FormulaStore& s, const Trace& t) : s_(s), t_(t) {}

  bool at(Formula f, std::size_t i) {
    auto& row = memo_[f.id];
    if (row.empty()) row.assign(t_.size(), -1);
    if (row[i] >= 0) return row[i] != 0;
    bool v = compute(f, i);
    memo_[f.id][i] = v ? 1 : 0;
    return v;
  }

 private:
  bool compute(Formula f, std::size_t i) {
    const std::size_t n = t_.size();
    const auto& k = s_.children(f);
    switch (s_.kind(f)) {
      case Kind::ff:
        return false;
      case Kind::tt:
        return true;
      case Kind::ap: {
        std::uint32_t a = s_.ap_index(f);
        return a < t_[i].size() && t_[i][a];
      }
      case Kind::not_:
        return !at(k[0], i);
      case Kind::and_:
        for (Formula c : k)
          if (!at(c, i)) return false;
        return true;
      case Kind::or_:
        for (Formula c : k)
          if (at(c, i)) return true;
        return false;
      case Kind::xor_:
        return at(k[0], i) != at(k[1], i);
      case Kind::equiv:
        return at(k[0], i) == at(k[1], i);
      case Kind::next:
        return i + 1 < n && at(k[0], i + 1);
      case Kind::weak_next:
        return i + 1 >= n || at(k[0], i + 1);
      case Kind::finally:
        for (std::size_t j = i; j < n; ++j)
          if (at(k[0], j)) return true;
        return false;
      case Kind::globally:
        for (std::size_t j = i; j < n; ++j)
          if (!at(k[0], j)) return false;
        return true;
      case Kind::until:
        for (std::size_t j = i; j < n; ++j) {
          if (at(k[1], j)) return true;
          if (!at(k[0], j)) return false;
        }
        return false;
      case Kind::release:
        for (std::size_t j = i; j < n; ++j) {
          if (!at(k[1], j)) return false;
          if (at(k[0], j)) return true;
        }
        return true;
      case Kind::weak_until:
        for (std::size_t j = i; j < n; ++j) {
          if (at(k[1], j)) return true;
          if (!at(k[0], j)) return false;
        }
        return true;
      case Kind::strong_release:
        for (std::size_t j = i; j < n; ++j) {
          if (!at(k[1], j)) return false;
          if (at(k[0], j)) return true;
        }
        return false;
    }
    throw Error(ErrorKind::internal, "ltlf: unknown kind in evaluate");
  }

  const FormulaStore& s_;
  const Trace& t_;
  std::unordered_map<std::uint32_t, std::vector<std::int8_t>> memo_;
};

}  // namespace

bool evaluate(const FormulaStore& store, Formula f, const Trace& trace, std::size_t pos) {
  if (pos >= trace.size())
    throw Error(ErrorKind::usage, "ltlf: evaluate needs a position inside a non-empty trace");
  Evaluator ev(store, trace);
  return ev.at(f, pos);
}

}  // namespace quasar::ltlf
