// Lexer, s-expression reader and the domain/problem parser with name resolution. Every
// error names file:line:column of the offending token and, for unknown names, the closest
// known name.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <set>
#include <sstream>

#include "pddl/ast.hpp"
#include "pddl/pddl.hpp"

namespace quasar::pddl::detail {

namespace {

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& msg) {
  throw Error(ErrorKind::input, SourceLoc{file, line, column}, msg);
}
[[noreturn]] void fail(const std::string& file, const SExpr& at, const std::string& msg) {
  fail(file, at.line, at.column, msg);
}

std::string describe(const SExpr& e) {
  if (!e.is_list) return "'" + e.text + "'";
  if (!e.items.empty() && !e.items[0].is_list) return "'(" + e.items[0].text + " ...)'";
  return "a list";
}

}  // namespace

SExpr::~SExpr() {
  if (items.empty()) return;
  // Move the subtrees onto an explicit stack, emptying each node before it is freed.
  std::vector<SExpr> pending = std::move(items);
  while (!pending.empty()) {
    SExpr e = std::move(pending.back());
    pending.pop_back();
    for (auto& k : e.items) pending.push_back(std::move(k));
    e.items.clear();
  }
}

std::vector<SExpr> read_sexprs(const std::string& text, const std::string& file) {
  std::vector<SExpr> top;
  std::vector<SExpr> stack;  // open lists
  int line = 1, column = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto push = [&](SExpr e) {
    if (stack.empty())
      top.push_back(std::move(e));
    else
      stack.back().items.push_back(std::move(e));
  };
  while (i < n) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      column = 1;
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++column;
      ++i;
      continue;
    }
    if (c == ';') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '(') {
      if (stack.size() >= static_cast<std::size_t>(kMaxNesting))
        fail(file, line, column,
             "lists nested deeper than " + std::to_string(kMaxNesting) + " levels");
      SExpr e;
      e.is_list = true;
      e.line = line;
      e.column = column;
      stack.push_back(std::move(e));
      ++column;
      ++i;
      continue;
    }
    if (c == ')') {
      if (stack.empty()) fail(file, line, column, "unbalanced parentheses: unexpected ')'");
      SExpr e = std::move(stack.back());
      stack.pop_back();
      push(std::move(e));
      ++column;
      ++i;
      continue;
    }
    SExpr e;
    e.line = line;
    e.column = column;
    while (i < n) {
      char d = text[i];
      if (d == '(' || d == ')' || d == ';' || std::isspace(static_cast<unsigned char>(d))) break;
      e.text.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(d))));
      ++i;
      ++column;
    }
    // Names reach JSON outputs and terminals: a byte that is not UTF-8 is an input error
    // here, with its position, rather than a failure far downstream.
    if (const std::size_t bad = utf8_error_offset(e.text); bad != std::string::npos) {
      static const char* const hex = "0123456789abcdef";
      const auto b = static_cast<unsigned char>(e.text[bad]);
      fail(file, e.line, e.column + static_cast<int>(bad),
           std::string("invalid UTF-8 in a name (byte 0x") + hex[b >> 4] + hex[b & 15] +
               "): names must be UTF-8 text");
    }
    push(std::move(e));
  }
  if (!stack.empty())
    fail(file, stack.back().line, stack.back().column,
         "unbalanced parentheses: '(' is never closed");
  return top;
}

std::string suggestion(const std::string& name, const std::vector<std::string>& candidates) {
  std::size_t best = static_cast<std::size_t>(-1);
  const std::string* pick = nullptr;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(name, c);
    if (d < best) {
      best = d;
      pick = &c;
    }
  }
  std::size_t limit = std::max<std::size_t>(1, std::max(name.size(), pick ? pick->size() : 0) / 3);
  if (pick && best <= limit) return " (did you mean '" + *pick + "'?)";
  return "";
}

bool is_subtype(const Domain& d, int t, int ancestor) {
  for (int guard = 0; t >= 0 && guard <= static_cast<int>(d.types.size()); ++guard) {
    if (t == ancestor) return true;
    t = d.types[t].parent;
  }
  return false;
}

bool object_has_type(const Domain& d, const TypeSpec& spec, const TypeSpec& target) {
  for (int t : spec)
    for (int a : target)
      if (is_subtype(d, t, a)) return true;
  return false;
}

namespace {

const std::set<std::string>& supported_requirements() {
  static const std::set<std::string> s = {":strips",
                                          ":typing",
                                          ":negative-preconditions",
                                          ":equality",
                                          ":disjunctive-preconditions",
                                          ":existential-preconditions",
                                          ":universal-preconditions",
                                          ":quantified-preconditions",
                                          ":conditional-effects",
                                          ":action-costs",
                                          ":adl",
                                          ":numeric-fluents",
                                          ":fluents"};
  return s;
}

/// One entry of a typed list: a name and the s-expression of its type (null = object).
struct TypedName {
  const SExpr* name;
  const SExpr* type;
};

std::vector<TypedName> typed_list(const std::string& file, const SExpr& list, std::size_t from,
                                  bool variables) {
  std::vector<TypedName> out;
  std::size_t pending = 0;
  for (std::size_t i = from; i < list.items.size(); ++i) {
    const SExpr& it = list.items[i];
    if (!it.is_list && it.text == "-") {
      if (i + 1 >= list.items.size()) fail(file, it, "missing type after '-'");
      if (pending == 0) fail(file, it, "'-' without names before it");
      const SExpr* ty = &list.items[i + 1];
      for (std::size_t k = out.size() - pending; k < out.size(); ++k) out[k].type = ty;
      pending = 0;
      ++i;
      continue;
    }
    if (it.is_list) fail(file, it, "expected a name, found " + describe(it));
    if (variables && it.text[0] != '?')
      fail(file, it, "expected a variable (starting with '?'), found '" + it.text + "'");
    if (!variables && it.text[0] == '?')
      fail(file, it, "expected a name, found variable '" + it.text + "'");
    out.push_back({&it, nullptr});
    ++pending;
  }
  return out;
}

bool is_number(const std::string& s, double* value) {
  if (s.empty()) return false;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  if (!std::isfinite(v)) return false;
  *value = v;
  return true;
}

/// Shared resolution context for domain and problem parsing.
class Parser {
 public:
  Parser(std::string file, Domain& d) : file_(std::move(file)), d_(d) {}

  int type_index(const std::string& name) const {
    for (std::size_t i = 0; i < d_.types.size(); ++i)
      if (d_.types[i].name == name) return static_cast<int>(i);
    return -1;
  }

  std::vector<std::string> type_names() const {
    std::vector<std::string> v;
    for (const auto& t : d_.types) v.push_back(t.name);
    return v;
  }

  TypeSpec resolve_type(const SExpr* ty) const {
    if (!ty) return {0};
    if (ty->is_list) {
      if (ty->items.empty() || ty->items[0].is_list || ty->items[0].text != "either")
        fail(file_, *ty, "expected a type name or (either ...), found " + describe(*ty));
      if (ty->items.size() < 2) fail(file_, *ty, "(either) needs at least one type");
      TypeSpec spec;
      for (std::size_t i = 1; i < ty->items.size(); ++i) {
        auto sub = resolve_type(&ty->items[i]);
        if (ty->items[i].is_list) fail(file_, ty->items[i], "nested (either ...) is not allowed");
        spec.insert(spec.end(), sub.begin(), sub.end());
      }
      return spec;
    }
    int t = type_index(ty->text);
    if (t < 0)
      fail(file_, *ty, "undefined type '" + ty->text + "'" + suggestion(ty->text, type_names()));
    return {t};
  }

  int predicate_index(const std::string& name) const {
    for (std::size_t i = 0; i < d_.predicates.size(); ++i)
      if (d_.predicates[i].name == name) return static_cast<int>(i);
    return -1;
  }
  int function_index(const std::string& name) const {
    for (std::size_t i = 0; i < d_.functions.size(); ++i)
      if (d_.functions[i].name == name) return static_cast<int>(i);
    return -1;
  }

  std::vector<Param> params(const SExpr& list, std::size_t from) {
    std::vector<Param> ps;
    for (const auto& tn : typed_list(file_, list, from, true)) {
      for (const auto& p : ps)
        if (p.name == tn.name->text)
          fail(file_, *tn.name, "duplicate parameter '" + tn.name->text + "'");
      ps.push_back({tn.name->text, resolve_type(tn.type)});
    }
    return ps;
  }

  // ---- scope for formulas ----
  std::vector<Param>* slots_ = nullptr;
  std::vector<std::pair<std::string, int>> scope_;
  const std::vector<ObjectDef>* objects_ = nullptr;  // constants (domain) or all objects
  bool in_problem_ = false;

  int object_index(const std::string& name) const {
    for (std::size_t i = 0; i < objects_->size(); ++i)
      if ((*objects_)[i].name == name) return static_cast<int>(i);
    return -1;
  }

  Term term(const SExpr& e) {
    if (e.is_list)
      fail(file_, e,
           "expected a variable or " + std::string(in_problem_ ? "object" : "constant") +
               ", found " + describe(e) + " (function terms are only allowed in cost expressions)");
    if (e.text[0] == '?') {
      for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
        if (it->first == e.text) return Term{it->second, -1};
      std::vector<std::string> names;
      for (const auto& s : scope_) names.push_back(s.first);
      fail(file_, e, "unknown variable '" + e.text + "'" + suggestion(e.text, names));
    }
    int o = object_index(e.text);
    if (o < 0) {
      std::vector<std::string> names;
      for (const auto& ob : *objects_) names.push_back(ob.name);
      fail(file_, e,
           std::string(in_problem_ ? "undefined object '" : "undefined constant '") + e.text + "'" +
               suggestion(e.text, names));
    }
    return Term{-1, o};
  }

  std::vector<Term> terms(const SExpr& list, std::size_t from) {
    std::vector<Term> ts;
    for (std::size_t i = from; i < list.items.size(); ++i) ts.push_back(term(list.items[i]));
    return ts;
  }

  std::vector<int> bind(const SExpr& vars) {
    if (!vars.is_list) fail(file_, vars, "expected a parameter list, found " + describe(vars));
    std::vector<int> out;
    for (auto& p : params(vars, 0)) {
      int slot = static_cast<int>(slots_->size());
      slots_->push_back(p);
      scope_.emplace_back(p.name, slot);
      out.push_back(slot);
    }
    return out;
  }

  const std::string& head(const SExpr& e, const char* what) {
    if (!e.is_list) fail(file_, e, std::string("expected ") + what + ", found " + describe(e));
    if (e.items.empty() || e.items[0].is_list)
      fail(file_, e, std::string("expected ") + what + ", found " + describe(e));
    return e.items[0].text;
  }

  void arity(const SExpr& e, std::size_t args, const std::string& what) {
    if (e.items.size() != args + 1)
      fail(file_, e,
           "'" + what + "' expects " + std::to_string(args) + " argument" + (args == 1 ? "" : "s") +
               ", got " + std::to_string(e.items.size() - 1));
  }

  Cond atom_like(const SExpr& e, bool allow_types) {
    const std::string& name = e.items[0].text;
    Cond c;
    c.line = e.line;
    c.column = e.column;
    int p = predicate_index(name);
    if (p >= 0) {
      std::size_t want = d_.predicates[p].params.size();
      if (e.items.size() - 1 != want)
        fail(file_, e,
             "arity mismatch: predicate '" + name + "' takes " + std::to_string(want) +
                 " argument" + (want == 1 ? "" : "s") + ", got " +
                 std::to_string(e.items.size() - 1));
      c.kind = Cond::Kind::atom;
      c.pred = p;
      c.terms = terms(e, 1);
      return c;
    }
    int t = type_index(name);
    if (t >= 0 && allow_types) {
      if (e.items.size() != 2)
        fail(file_, e,
             "arity mismatch: type '" + name + "' used as a predicate takes 1 argument, got " +
                 std::to_string(e.items.size() - 1));
      c.kind = Cond::Kind::type_atom;
      c.pred = t;
      c.terms = terms(e, 1);
      return c;
    }
    std::vector<std::string> names;
    for (const auto& pd : d_.predicates) names.push_back(pd.name);
    if (allow_types)
      for (const auto& td : d_.types) names.push_back(td.name);
    if (t >= 0)
      fail(file_, e.items[0], "type '" + name + "' cannot be used here (only in conditions)");
    fail(file_, e.items[0], "undefined predicate '" + name + "'" + suggestion(name, names));
  }

  /// Checks that ground argument k of an atom of `pred` has the declared type.
  void check_argument_types(const SExpr& atom, const std::vector<Term>& ts,
                            const std::vector<Param>& params, const std::string& what) {
    for (std::size_t k = 0; k < ts.size() && k < params.size(); ++k) {
      if (ts[k].obj < 0) continue;
      const ObjectDef& o = (*objects_)[ts[k].obj];
      if (object_has_type(d_, o.type, params[k].type)) continue;
      fail(file_, atom.items[k + 1],
           "ill-typed argument " + std::to_string(k + 1) + " of " + what + ": '" + o.name +
               "' is " + type_text(o.type) + ", the parameter " + params[k].name + " is " +
               type_text(params[k].type));
    }
  }

  std::string type_text(const TypeSpec& t) const {
    std::string out;
    for (std::size_t i = 0; i < t.size(); ++i) out += (i ? " or " : "") + d_.types[t[i]].name;
    return out.empty() ? "object" : out;
  }

  Cond condition(const SExpr& e) {
    Cond c;
    c.line = e.line;
    c.column = e.column;
    if (e.is_list && e.items.empty()) return c;  // () = true
    const std::string& h = head(e, "a condition");
    if (h == "and" || h == "or") {
      c.kind = h == "and" ? Cond::Kind::conj : Cond::Kind::disj;
      for (std::size_t i = 1; i < e.items.size(); ++i) c.kids.push_back(condition(e.items[i]));
      return c;
    }
    if (h == "not") {
      arity(e, 1, "not");
      c.kind = Cond::Kind::neg;
      c.kids.push_back(condition(e.items[1]));
      return c;
    }
    if (h == "imply") {
      arity(e, 2, "imply");
      c.kind = Cond::Kind::imply;
      c.kids.push_back(condition(e.items[1]));
      c.kids.push_back(condition(e.items[2]));
      return c;
    }
    if (h == "exists" || h == "forall") {
      arity(e, 2, h);
      c.kind = h == "exists" ? Cond::Kind::exists : Cond::Kind::forall;
      std::size_t mark = scope_.size();
      c.qvars = bind(e.items[1]);
      c.kids.push_back(condition(e.items[2]));
      scope_.resize(mark);
      return c;
    }
    if (h == "=") {
      arity(e, 2, "=");
      if (e.items[1].is_list || e.items[2].is_list)
        fail(file_, e, "numeric comparisons are not supported (numbers only as action costs)");
      c.kind = Cond::Kind::equal;
      c.terms = terms(e, 1);
      return c;
    }
    if (h == "<" || h == ">" || h == "<=" || h == ">=")
      fail(file_, e.items[0],
           "numeric comparison '" + h + "' is not supported (numbers only as action costs)");
    if (h == "when" || h == "increase")
      fail(file_, e.items[0], "'" + h + "' is an effect, not a condition");
    return atom_like(e, true);
  }

  NumExpr number(const SExpr& e) {
    NumExpr x;
    x.line = e.line;
    x.column = e.column;
    if (!e.is_list) {
      if (!is_number(e.text, &x.value))
        fail(file_, e, "expected a number or a function term, found '" + e.text + "'");
      return x;
    }
    const std::string& h = head(e, "a numeric expression");
    if (h == "+" || h == "-" || h == "*" || h == "/") {
      if (e.items.size() < 2 || (h != "-" && e.items.size() < 3) || e.items.size() > 3)
        fail(file_, e, "'" + h + "' expects two arguments");
      x.kind = h == "+"   ? NumExpr::Kind::add
               : h == "-" ? NumExpr::Kind::sub
               : h == "*" ? NumExpr::Kind::mul
                          : NumExpr::Kind::div;
      if (e.items.size() == 2) {  // unary minus
        NumExpr zero;
        x.kids.push_back(zero);
      }
      for (std::size_t i = 1; i < e.items.size(); ++i) x.kids.push_back(number(e.items[i]));
      return x;
    }
    int f = function_index(h);
    if (f < 0) {
      std::vector<std::string> names;
      for (const auto& fd : d_.functions) names.push_back(fd.name);
      fail(file_, e.items[0], "undefined function '" + h + "'" + suggestion(h, names));
    }
    if (f == d_.total_cost) fail(file_, e, "(total-cost) cannot be used inside a cost expression");
    std::size_t want = d_.functions[f].params.size();
    if (e.items.size() - 1 != want)
      fail(file_, e,
           "arity mismatch: function '" + h + "' takes " + std::to_string(want) + " argument" +
               (want == 1 ? "" : "s") + ", got " + std::to_string(e.items.size() - 1));
    x.kind = NumExpr::Kind::function;
    x.func = f;
    x.terms = terms(e, 1);
    return x;
  }

  Eff effect(const SExpr& e) {
    Eff x;
    x.line = e.line;
    x.column = e.column;
    if (e.is_list && e.items.empty()) return x;  // () = no effect
    const std::string& h = head(e, "an effect");
    if (h == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) x.kids.push_back(effect(e.items[i]));
      return x;
    }
    if (h == "forall") {
      arity(e, 2, "forall");
      x.kind = Eff::Kind::forall;
      std::size_t mark = scope_.size();
      x.qvars = bind(e.items[1]);
      x.kids.push_back(effect(e.items[2]));
      scope_.resize(mark);
      return x;
    }
    if (h == "when") {
      arity(e, 2, "when");
      x.kind = Eff::Kind::when;
      x.cond = condition(e.items[1]);
      x.kids.push_back(effect(e.items[2]));
      return x;
    }
    if (h == "not") {
      arity(e, 1, "not");
      const SExpr& a = e.items[1];
      head(a, "an atom");
      if (a.items[0].text == "=") fail(file_, a, "equality cannot be an effect");
      Cond c = atom_like(a, false);
      x.kind = Eff::Kind::del;
      x.pred = c.pred;
      x.terms = c.terms;
      return x;
    }
    if (h == "increase") {
      arity(e, 2, "increase");
      const SExpr& target = e.items[1];
      if (!target.is_list || target.items.size() != 1 || target.items[0].is_list ||
          target.items[0].text != "total-cost")
        fail(file_, target,
             "only (increase (total-cost) ...) is supported (numbers only as action costs)");
      if (d_.total_cost < 0)
        fail(file_, target, "function 'total-cost' is not declared in :functions");
      d_.uses_costs = true;
      x.kind = Eff::Kind::cost;
      x.amount = number(e.items[2]);
      return x;
    }
    if (h == "decrease" || h == "assign" || h == "scale-up" || h == "scale-down")
      fail(file_, e.items[0],
           "numeric effect '" + h + "' is not supported (only (increase (total-cost) ...))");
    if (h == "or" || h == "exists" || h == "imply" || h == "=")
      fail(file_, e.items[0], "'" + h + "' is not allowed in an effect");
    Cond c = atom_like(e, false);
    x.kind = Eff::Kind::add;
    x.pred = c.pred;
    x.terms = c.terms;
    return x;
  }

  void requirements(const SExpr& sec) {
    for (std::size_t i = 1; i < sec.items.size(); ++i) {
      const SExpr& r = sec.items[i];
      if (r.is_list) fail(file_, r, "expected a requirement flag, found " + describe(r));
      if (!supported_requirements().count(r.text)) {
        std::vector<std::string> names(supported_requirements().begin(),
                                       supported_requirements().end());
        fail(file_, r, "unsupported requirement '" + r.text + "'" + suggestion(r.text, names));
      }
      if (r.text == ":action-costs") d_.uses_costs = true;
    }
  }

  std::vector<ObjectDef> objects(const SExpr& sec, bool constant,
                                 const std::vector<ObjectDef>& existing) {
    std::vector<ObjectDef> out;
    for (const auto& tn : typed_list(file_, sec, 1, false)) {
      const ObjectDef* dup = nullptr;
      for (const auto& o : existing)
        if (o.name == tn.name->text) dup = &o;
      for (const auto& o : out)
        if (o.name == tn.name->text) dup = &o;
      if (dup)
        fail(file_, *tn.name,
             "duplicate definition of " + std::string(dup->constant ? "constant '" : "object '") +
                 tn.name->text + "' (first defined at line " + std::to_string(dup->line) + ")");
      if (!tn.type && d_.types.size() > 1)
        fail(file_, *tn.name,
             std::string(constant ? "constant '" : "object '") + tn.name->text +
                 "' has no type, but the domain declares types (write '" + tn.name->text +
                 " - TYPE'; '- object' if it has none of them)");
      ObjectDef o;
      o.name = tn.name->text;
      o.type = resolve_type(tn.type);
      o.constant = constant;
      o.line = tn.name->line;
      o.column = tn.name->column;
      out.push_back(std::move(o));
    }
    return out;
  }

  std::string file_;
  Domain& d_;
};

const SExpr& expect_define(const std::vector<SExpr>& top, const std::string& file, const char* kind,
                           std::string* name) {
  if (top.empty()) fail(file, 1, 1, std::string("empty file: expected (define (") + kind + " ...)");
  if (top.size() > 1) fail(file, top[1], "unexpected text after the end of the definition");
  const SExpr& def = top[0];
  if (!def.is_list || def.items.empty() || def.items[0].is_list || def.items[0].text != "define")
    fail(file, def, std::string("expected (define (") + kind + " NAME) ...)");
  if (def.items.size() < 2 || !def.items[1].is_list || def.items[1].items.size() != 2 ||
      def.items[1].items[0].is_list || def.items[1].items[0].text != kind ||
      def.items[1].items[1].is_list)
    fail(file, def.items.size() > 1 ? def.items[1] : def,
         std::string("expected (") + kind + " NAME) after define");
  *name = def.items[1].items[1].text;
  return def;
}

/// (:metric minimize|maximize EXPR): EXPR may use numbers, + - * / and declared functions.
void check_metric(const std::string& file, Parser& p, const SExpr& sec) {
  if (sec.items.size() != 3 || sec.items[1].is_list ||
      (sec.items[1].text != "minimize" && sec.items[1].text != "maximize"))
    fail(file, sec, "expected (:metric minimize EXPRESSION) or (:metric maximize EXPRESSION)");
  std::vector<const SExpr*> todo{&sec.items[2]};
  while (!todo.empty()) {
    const SExpr& e = *todo.back();
    todo.pop_back();
    double v = 0;
    if (!e.is_list) {
      if (is_number(e.text, &v)) continue;
      fail(file, e, "expected a number or a function term in :metric, found '" + e.text + "'");
    }
    const std::string& h = p.head(e, "a numeric expression");
    if (h == "+" || h == "-" || h == "*" || h == "/") {
      if (e.items.size() < 2) fail(file, e, "'" + h + "' needs arguments");
      for (std::size_t i = 1; i < e.items.size(); ++i) todo.push_back(&e.items[i]);
      continue;
    }
    int f = p.function_index(h);
    if (f < 0) {
      std::vector<std::string> names;
      for (const auto& fd : p.d_.functions) names.push_back(fd.name);
      fail(file, e.items[0], ":metric uses undefined function '" + h + "'" + suggestion(h, names));
    }
    std::size_t want = p.d_.functions[f].params.size();
    if (e.items.size() - 1 != want)
      fail(file, e,
           "arity mismatch: function '" + h + "' takes " + std::to_string(want) + " argument" +
               (want == 1 ? "" : "s") + ", got " + std::to_string(e.items.size() - 1));
    std::vector<Term> ts = p.terms(e, 1);
    for (std::size_t k = 0; k < ts.size(); ++k)
      if (ts[k].obj < 0) fail(file, e.items[k + 1], "variables are not allowed in :metric");
    p.check_argument_types(e, ts, p.d_.functions[f].params, "function '" + h + "'");
  }
}

/// A --fact / scenario "facts" atom: a declared static predicate over typed objects.
void add_fact(Parser& p, const Domain& d, Problem& pr, const std::string& fact) {
  auto bad = [&](const std::string& why) {
    return Error(ErrorKind::usage, "fact '" + fact + "': " + why);
  };
  GroundAtom atom = parse_fact(fact);
  int pred = p.predicate_index(atom.predicate);
  if (pred < 0) {
    std::vector<std::string> names;
    for (const auto& pd : d.predicates) names.push_back(pd.name);
    throw bad("undefined predicate '" + atom.predicate + "'" + suggestion(atom.predicate, names));
  }
  const PredicateDef& pd = d.predicates[pred];
  if (atom.args.size() != pd.params.size())
    throw bad("predicate '" + pd.name + "' takes " + std::to_string(pd.params.size()) +
              " argument" + (pd.params.size() == 1 ? "" : "s") + ", got " +
              std::to_string(atom.args.size()));
  if (!is_static_predicate(d, pred))
    throw bad("predicate '" + pd.name +
              "' is changed by an action (facts must be static: use the problem's :init)");
  std::vector<int> args;
  std::vector<std::string> names;
  for (const auto& o : pr.objects) names.push_back(o.name);
  for (std::size_t k = 0; k < atom.args.size(); ++k) {
    const std::string& a = atom.args[k];
    auto it = std::find(names.begin(), names.end(), a);
    if (it == names.end()) throw bad("undefined object '" + a + "'" + suggestion(a, names));
    const ObjectDef& o = pr.objects[it - names.begin()];
    if (!object_has_type(d, o.type, pd.params[k].type))
      throw bad("ill-typed argument " + std::to_string(k + 1) + ": '" + a + "' is " +
                p.type_text(o.type) + ", the parameter " + pd.params[k].name + " is " +
                p.type_text(pd.params[k].type));
    args.push_back(static_cast<int>(it - names.begin()));
  }
  pr.init_atoms.emplace_back(pred, std::move(args));
}

/// The domain's sections by kind: requirements, types, constants, predicates, functions,
/// actions, human-actions (only :action may repeat).
using Sections = std::array<std::vector<const SExpr*>, 7>;

Sections sort_sections(const SExpr& def, const std::string& file) {
  Sections by_kind;
  for (std::size_t i = 2; i < def.items.size(); ++i) {
    const SExpr& sec = def.items[i];
    if (!sec.is_list || sec.items.empty() || sec.items[0].is_list)
      fail(file, sec, "expected a section like (:predicates ...), found " + describe(sec));
    const std::string& k = sec.items[0].text;
    int slot = k == ":requirements"    ? 0
               : k == ":types"         ? 1
               : k == ":constants"     ? 2
               : k == ":predicates"    ? 3
               : k == ":functions"     ? 4
               : k == ":action"        ? 5
               : k == ":human-actions" ? 6
                                       : -1;
    if (slot < 0) {
      if (k == ":durative-action" || k == ":derived" || k == ":constraints")
        fail(file, sec.items[0], "unsupported section '" + k + "'");
      fail(file, sec.items[0],
           "unknown domain section '" + k + "'" +
               suggestion(k, {":requirements", ":types", ":constants", ":predicates", ":functions",
                              ":action", ":human-actions"}));
    }
    if (slot != 5 && !by_kind[slot].empty())
      fail(file, sec.items[0], "duplicate section '" + k + "'");
    by_kind[slot].push_back(&sec);
  }
  return by_kind;
}

void declare_types(Parser& p, Domain& d, const std::string& file, const SExpr& s) {
  auto entries = typed_list(file, s, 1, false);
  // Declare every name first (children, then parents not declared as children).
  std::vector<std::pair<const SExpr*, const SExpr*>> child_parent;
  for (const auto& tn : entries) {
    if (tn.name->text == "object") fail(file, *tn.name, "type 'object' is predefined");
    if (p.type_index(tn.name->text) >= 0)
      fail(file, *tn.name, "duplicate definition of type '" + tn.name->text + "'");
    if (tn.type && tn.type->is_list)
      fail(file, *tn.type, "(either ...) is not supported as a supertype");
    d.types.push_back({tn.name->text, 0});
    child_parent.emplace_back(tn.name, tn.type);
  }
  for (const auto& [child, parent] : child_parent) {
    if (!parent) continue;
    int pt = p.type_index(parent->text);
    if (pt < 0) {  // a supertype mentioned only as a parent: declared implicitly
      d.types.push_back({parent->text, 0});
      pt = static_cast<int>(d.types.size()) - 1;
    }
    int ct = p.type_index(child->text);
    if (is_subtype(d, pt, ct))
      fail(file, *parent,
           "cyclic type hierarchy: '" + child->text + "' and '" + parent->text + "'");
    d.types[ct].parent = pt;
  }
}

void declare_predicates(Parser& p, Domain& d, const std::string& file, const SExpr& s) {
  for (std::size_t i = 1; i < s.items.size(); ++i) {
    const SExpr& pe = s.items[i];
    if (!pe.is_list || pe.items.empty() || pe.items[0].is_list)
      fail(file, pe, "expected a predicate declaration (name ?params...), found " + describe(pe));
    const std::string& name = pe.items[0].text;
    if (p.predicate_index(name) >= 0)
      fail(file, pe.items[0], "duplicate definition of predicate '" + name + "'");
    if (name == "=" || name == "and" || name == "or" || name == "not")
      fail(file, pe.items[0], "'" + name + "' cannot be a predicate name");
    PredicateDef pd;
    pd.name = name;
    pd.params = p.params(pe, 1);
    pd.line = pe.line;
    pd.column = pe.column;
    d.predicates.push_back(std::move(pd));
  }
}

void declare_functions(Parser& p, Domain& d, const std::string& file, const SExpr& s) {
  for (std::size_t i = 1; i < s.items.size(); ++i) {
    const SExpr& fe = s.items[i];
    if (!fe.is_list && fe.text == "-") {  // "- number" after a group of functions
      if (i + 1 >= s.items.size() || s.items[i + 1].is_list || s.items[i + 1].text != "number")
        fail(file, fe, "only numeric functions ('- number') are supported");
      ++i;
      continue;
    }
    if (!fe.is_list || fe.items.empty() || fe.items[0].is_list)
      fail(file, fe, "expected a function declaration (name ?params...), found " + describe(fe));
    const std::string& name = fe.items[0].text;
    if (p.function_index(name) >= 0)
      fail(file, fe.items[0], "duplicate definition of function '" + name + "'");
    FunctionDef fd;
    fd.name = name;
    fd.params = p.params(fe, 1);
    if (name == "total-cost") {
      if (!fd.params.empty()) fail(file, fe, "'total-cost' takes no arguments");
      d.total_cost = static_cast<int>(d.functions.size());
    }
    d.functions.push_back(std::move(fd));
  }
}

void define_action(Parser& p, Domain& d, const std::string& file, const SExpr& s) {
  ActionDef a;
  if (s.items.size() < 2 || s.items[1].is_list)
    fail(file, s, "expected an action name after :action");
  a.name = s.items[1].text;
  a.line = s.line;
  a.column = s.column;
  for (const auto& other : d.actions)
    if (other.name == a.name)
      fail(file, s.items[1], "duplicate definition of action '" + a.name + "'");
  const SExpr *params = nullptr, *pre = nullptr, *eff = nullptr;
  for (std::size_t i = 2; i < s.items.size(); i += 2) {
    const SExpr& key = s.items[i];
    if (key.is_list || i + 1 >= s.items.size())
      fail(file, key, "expected :parameters, :precondition or :effect followed by a value");
    const SExpr** target = key.text == ":parameters"     ? &params
                           : key.text == ":precondition" ? &pre
                           : key.text == ":effect"       ? &eff
                                                         : nullptr;
    if (!target)
      fail(file, key,
           "unknown action field '" + key.text + "'" +
               suggestion(key.text, {":parameters", ":precondition", ":effect"}));
    if (*target) fail(file, key, "duplicate action field '" + key.text + "'");
    *target = &s.items[i + 1];
  }
  p.slots_ = &a.slots;
  p.objects_ = &d.constants;
  p.in_problem_ = false;
  p.scope_.clear();
  if (params) {
    if (!params->is_list) fail(file, *params, "expected a parameter list");
    a.slots = p.params(*params, 0);
    for (std::size_t k = 0; k < a.slots.size(); ++k)
      p.scope_.emplace_back(a.slots[k].name, static_cast<int>(k));
  }
  a.num_params = static_cast<int>(a.slots.size());
  if (pre) a.pre = p.condition(*pre);
  if (eff) a.eff = p.effect(*eff);
  p.slots_ = nullptr;
  d.actions.push_back(std::move(a));
}

/// (:human-actions NAME ...): the actions the human owns, stated by the domain itself.
void declare_human_actions(Domain& d, const std::string& file, const SExpr& s) {
  d.declares_human = true;
  std::vector<std::string> names;
  for (const auto& a : d.actions) names.push_back(a.name);
  for (std::size_t i = 1; i < s.items.size(); ++i) {
    const SExpr& n = s.items[i];
    if (n.is_list) fail(file, n, "expected an action name, found " + describe(n));
    auto it = std::find(names.begin(), names.end(), n.text);
    if (it == names.end())
      fail(file, n,
           "(:human-actions ...) names undefined action '" + n.text + "'" +
               suggestion(n.text, names));
    int idx = static_cast<int>(it - names.begin());
    if (std::find(d.human_actions.begin(), d.human_actions.end(), idx) != d.human_actions.end())
      fail(file, n, "action '" + n.text + "' is listed twice in (:human-actions ...)");
    d.human_actions.push_back(idx);
  }
}

/// The names problems may give this domain besides its own, from comment lines
/// `; quasar-also-named: NAME ...` (a comment, so other planners read the file unchanged).
/// The shipped domains name the reference's domain this way: its problem files, used
/// unchanged, then raise no name-mismatch warning.
std::vector<std::string> also_named(const std::string& text) {
  static const std::string kTag = "quasar-also-named:";
  std::vector<std::string> names;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::size_t i = at;
    while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
    if (i < end && text[i] == ';') {
      while (i < end && text[i] == ';') ++i;
      while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
      if (text.compare(i, kTag.size(), kTag) == 0) {
        std::istringstream words(text.substr(i + kTag.size(), end - i - kTag.size()));
        for (std::string w; words >> w;) {
          for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
          names.push_back(w);
        }
      }
    }
    at = end + 1;
  }
  return names;
}

}  // namespace

Domain parse_domain(const std::string& text, const std::string& file) {
  Domain d;
  d.file = file;
  auto top = read_sexprs(text, file);
  const SExpr& def = expect_define(top, file, "domain", &d.name);
  d.also_named = also_named(text);
  d.types.push_back({"object", -1});
  Parser p(file, d);
  const Sections by_kind = sort_sections(def, file);
  for (auto* s : by_kind[0]) p.requirements(*s);
  for (auto* s : by_kind[1]) declare_types(p, d, file, *s);
  for (auto* s : by_kind[2]) d.constants = p.objects(*s, true, {});
  for (auto* s : by_kind[3]) declare_predicates(p, d, file, *s);
  for (auto* s : by_kind[4]) declare_functions(p, d, file, *s);
  for (auto* s : by_kind[5]) define_action(p, d, file, *s);
  for (auto* s : by_kind[6]) declare_human_actions(d, file, *s);
  return d;
}

bool is_static_predicate(const Domain& d, int pred) {
  std::vector<const Eff*> todo;
  for (const auto& a : d.actions) todo.push_back(&a.eff);
  while (!todo.empty()) {
    const Eff* e = todo.back();
    todo.pop_back();
    if ((e->kind == Eff::Kind::add || e->kind == Eff::Kind::del) && e->pred == pred) return false;
    for (const auto& k : e->kids) todo.push_back(&k);
  }
  return true;
}

Problem parse_problem(const std::string& text, const std::string& file, const Domain& domain,
                      const std::vector<std::string>& facts) {
  Problem pr;
  pr.file = file;
  auto top = read_sexprs(text, file);
  const SExpr& def = expect_define(top, file, "problem", &pr.name);
  Domain d = domain;  // the parser needs a mutable domain; a problem never changes it
  Parser p(file, d);
  pr.objects = domain.constants;
  const SExpr *objects = nullptr, *init = nullptr, *goal = nullptr, *metric = nullptr;
  for (std::size_t i = 2; i < def.items.size(); ++i) {
    const SExpr& sec = def.items[i];
    if (!sec.is_list || sec.items.empty() || sec.items[0].is_list)
      fail(file, sec, "expected a section like (:init ...), found " + describe(sec));
    const std::string& k = sec.items[0].text;
    if (k == ":domain") {
      if (sec.items.size() != 2 || sec.items[1].is_list) fail(file, sec, "expected (:domain NAME)");
      pr.domain_name = sec.items[1].text;
    } else if (k == ":requirements") {
      bool uses = d.uses_costs;
      p.requirements(sec);
      d.uses_costs = uses;  // a problem's requirements don't change the domain's cost model
    } else if (k == ":objects" || k == ":init" || k == ":goal") {
      const SExpr** target = k == ":objects" ? &objects : k == ":init" ? &init : &goal;
      if (*target) fail(file, sec.items[0], "duplicate section '" + k + "'");
      *target = &sec;
    } else if (k == ":metric") {
      // Checked, then ignored: the cost model is the domain's (increase (total-cost) ...).
      if (metric) fail(file, sec.items[0], "duplicate section ':metric'");
      metric = &sec;
    } else if (k == ":constraints") {
      fail(file, sec.items[0], "unsupported section ':constraints'");
    } else {
      fail(
          file, sec.items[0],
          "unknown problem section '" + k + "'" +
              suggestion(k, {":domain", ":requirements", ":objects", ":init", ":goal", ":metric"}));
    }
  }
  if (objects) {
    auto objs = p.objects(*objects, false, pr.objects);
    pr.objects.insert(pr.objects.end(), objs.begin(), objs.end());
  }
  p.objects_ = &pr.objects;
  p.in_problem_ = true;
  if (init) {
    for (std::size_t i = 1; i < init->items.size(); ++i) {
      const SExpr& a = init->items[i];
      const std::string& h = p.head(a, "an initial atom");
      if (h == "=") {
        p.arity(a, 2, "=");
        const SExpr& ft = a.items[1];
        double v = 0;
        if (a.items[2].is_list || !is_number(a.items[2].text, &v))
          fail(file, a.items[2], "expected a number as the function value");
        std::string fname = ft.is_list && !ft.items.empty() && !ft.items[0].is_list
                                ? ft.items[0].text
                                : (ft.is_list ? std::string() : ft.text);
        if (fname.empty()) fail(file, ft, "expected a function term");
        int f = p.function_index(fname);
        if (f < 0) {
          std::vector<std::string> names;
          for (const auto& fd : d.functions) names.push_back(fd.name);
          fail(file, ft.is_list ? ft.items[0] : ft,
               "undefined function '" + fname + "'" + suggestion(fname, names));
        }
        std::vector<int> args;
        if (ft.is_list) {
          std::size_t want = d.functions[f].params.size();
          if (ft.items.size() - 1 != want)
            fail(file, ft,
                 "arity mismatch: function '" + fname + "' takes " + std::to_string(want) +
                     " argument" + (want == 1 ? "" : "s") + ", got " +
                     std::to_string(ft.items.size() - 1));
          std::vector<Term> ts;
          for (std::size_t k = 1; k < ft.items.size(); ++k) {
            Term t = p.term(ft.items[k]);
            if (t.obj < 0) fail(file, ft.items[k], "variables are not allowed in :init");
            args.push_back(t.obj);
            ts.push_back(t);
          }
          p.check_argument_types(ft, ts, d.functions[f].params, "function '" + fname + "'");
        }
        auto key = std::make_pair(f, args);
        if (pr.init_values.count(key))
          fail(file, a, "duplicate value for function '" + fname + "'");
        pr.init_values[key] = v;
        continue;
      }
      double when = 0;
      if (h == "not" || (h == "at" && p.predicate_index(h) < 0 && a.items.size() == 3 &&
                         !a.items[1].is_list && is_number(a.items[1].text, &when)))
        fail(file, a.items[0], "'" + h + "' is not supported in :init (closed-world atoms only)");
      if (p.predicate_index(h) < 0 && p.type_index(h) >= 0)
        fail(file, a.items[0], "type '" + h + "' cannot be used as an atom in :init");
      Cond c = p.atom_like(a, false);
      std::vector<int> args;
      for (std::size_t k = 0; k < c.terms.size(); ++k) {
        if (c.terms[k].obj < 0) fail(file, a.items[k + 1], "variables are not allowed in :init");
        args.push_back(c.terms[k].obj);
      }
      p.check_argument_types(a, c.terms, d.predicates[c.pred].params,
                             "'" + d.predicates[c.pred].name + "'");
      pr.init_atoms.emplace_back(c.pred, std::move(args));
    }
  }
  for (const auto& fact : facts) add_fact(p, d, pr, fact);
  if (metric) check_metric(file, p, *metric);
  if (goal) {
    if (goal->items.size() != 2) fail(file, *goal, "expected (:goal CONDITION)");
    p.slots_ = &pr.goal_slots;
    p.scope_.clear();
    pr.goal = p.condition(goal->items[1]);
    pr.has_goal = true;
    p.slots_ = nullptr;
  }
  return pr;
}

}  // namespace quasar::pddl::detail
