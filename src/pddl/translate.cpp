// The pipeline (parse, ground, synthesise invariants) and the finite-domain encoding:
// a greedy cover of the atoms by mutex groups (largest first, as Fast Downward), one
// variable per chosen group (plus a "none" value if the group can be empty), one Boolean
// variable per remaining atom; preconditions, conditions and effects rewritten over them.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "common/files.hpp"
#include "pddl/ground.hpp"
#include "pddl/invariants.hpp"
#include "pddl/pddl.hpp"

namespace quasar::pddl {

std::string GroundAtom::str() const {
  std::string s = predicate + "(";
  for (std::size_t i = 0; i < args.size(); ++i) s += (i ? "," : "") + args[i];
  return s + ")";
}

std::string Operator::str() const {
  std::string s = name + "(";
  for (std::size_t i = 0; i < args.size(); ++i) s += (i ? "," : "") + args[i];
  s += ")";
  if (disjuncts > 1) {
    s += '[';
    s += std::to_string(disjunct);
    s += ']';
  }
  return s;
}

namespace {

using detail::GroundTask;
using detail::lit_atom;
using detail::lit_negated;

std::string read_file(const std::string& path) {
  return read_text_file(path, "file");
}

bool lit_less(const Literal& a, const Literal& b) {
  if (a.var != b.var) return a.var < b.var;
  if (a.positive != b.positive) return a.positive > b.positive;
  return a.value < b.value;
}
bool lit_eq(const Literal& a, const Literal& b) {
  return a.var == b.var && a.value == b.value && a.positive == b.positive;
}

class Encoder {
 public:
  Encoder(const detail::Domain& d, const detail::Problem& p, const GroundTask& gt,
          const TranslateOptions& opt)
      : d_(d), p_(p), gt_(gt), opt_(opt) {}

  Task run() {
    Task t;
    t.domain_name = d_.name;
    t.problem_name = p_.name;
    t.has_costs = d_.uses_costs;
    t.declares_human = d_.declares_human;
    for (int a : d_.human_actions) t.human_actions.push_back(d_.actions[a].name);
    if (!p_.domain_name.empty() && p_.domain_name != d_.name &&
        std::find(d_.also_named.begin(), d_.also_named.end(), p_.domain_name) ==
            d_.also_named.end())
      t.warnings.push_back("problem '" + p_.name + "' names domain '" + p_.domain_name +
                           "', used with domain '" + d_.name + "'");
    for (const auto& o : p_.objects) {
      Object ob;
      ob.name = o.name;
      for (std::size_t ty = 0; ty < d_.types.size(); ++ty)
        if (detail::object_has_type(d_, o.type, {static_cast<int>(ty)}))
          ob.types.push_back(d_.types[ty].name);
      t.objects.push_back(std::move(ob));
    }
    for (const auto& [pred, args] : gt_.atoms) t.atoms.push_back(atom(pred, args));
    for (const auto& [pred, args] : gt_.static_true) t.static_atoms.push_back(atom(pred, args));
    choose_variables(t);
    encode_operators(t);
    t.has_goal = gt_.has_goal;
    for (const auto& c : gt_.goal) {
      std::vector<Literal> g;
      for (int l : c) g.push_back(literal(l));
      if (simplify(g)) t.goal.push_back(std::move(g));
    }
    return t;
  }

 private:
  const detail::Domain& d_;
  const detail::Problem& p_;
  const GroundTask& gt_;
  const TranslateOptions& opt_;
  std::vector<int> var_of_;     // per atom
  std::vector<int> value_of_;   // per atom
  std::vector<char> is_group_;  // per variable
  std::vector<int> none_;       // per variable: value index of "none", or -1

  GroundAtom atom(int pred, const std::vector<int>& args) const {
    GroundAtom a;
    a.predicate = d_.predicates[pred].name;
    for (int o : args) a.args.push_back(p_.objects[o].name);
    return a;
  }

  void choose_variables(Task& t) {
    const std::size_t n = gt_.atoms.size();
    std::vector<detail::MutexGroup> groups;
    if (opt_.invariant_synthesis)
      groups = detail::synthesize_mutex_groups(d_, p_, gt_, opt_.deadline);
    opt_.deadline.check("PDDL invariant synthesis");
    // Greedy cover: repeatedly take the group with the most uncovered atoms (ties: earlier
    // schema, then smaller key), as Fast Downward's translator does.
    std::vector<char> covered(n, 0);
    struct Chosen {
      int schema;
      std::vector<int> key;
      std::string name;
      std::vector<int> atoms;
      std::size_t order;
    };
    std::vector<Chosen> chosen;
    std::vector<char> used(groups.size(), 0);
    std::map<int, std::size_t> schema_rank;
    while (true) {
      int best = -1;
      std::size_t best_size = 1;
      for (std::size_t g = 0; g < groups.size(); ++g) {
        if (used[g]) continue;
        std::size_t s = 0;
        for (int a : groups[g].atoms) s += !covered[a];
        if (s > best_size) {
          best_size = s;
          best = static_cast<int>(g);
        }
      }
      if (best < 0) break;
      used[best] = 1;
      Chosen c{groups[best].schema, groups[best].key, groups[best].name, {}, chosen.size()};
      for (int a : groups[best].atoms)
        if (!covered[a]) {
          covered[a] = 1;
          c.atoms.push_back(a);
        }
      schema_rank.emplace(c.schema, schema_rank.size());
      chosen.push_back(std::move(c));
    }
    // Stable, documented order: schemas in the order the cover first used them, groups of a
    // schema by key (object declaration order), then Boolean variables in atom order.
    std::sort(chosen.begin(), chosen.end(), [&](const Chosen& x, const Chosen& y) {
      if (x.schema != y.schema) return schema_rank[x.schema] < schema_rank[y.schema];
      return x.key < y.key;
    });
    var_of_.assign(n, -1);
    value_of_.assign(n, -1);
    std::vector<char> init(n, 0);
    for (int a : gt_.init) init[a] = 1;
    for (const auto& c : chosen) {
      Variable v;
      v.name = c.name;
      std::uint32_t idx = static_cast<std::uint32_t>(t.variables.size());
      for (int a : c.atoms) {
        var_of_[a] = static_cast<int>(idx);
        value_of_[a] = static_cast<int>(v.values.size());
        v.values.push_back(t.atoms[a].str());
        v.atom.push_back(a);
      }
      t.variables.push_back(std::move(v));
      is_group_.push_back(1);
      none_.push_back(-1);
    }
    for (std::size_t a = 0; a < n; ++a) {
      if (var_of_[a] >= 0) continue;
      Variable v;
      v.name = t.atoms[a].str();
      v.values = {"not " + v.name, v.name};
      v.atom = {-1, static_cast<std::int32_t>(a)};
      var_of_[a] = static_cast<int>(t.variables.size());
      value_of_[a] = 1;
      t.variables.push_back(std::move(v));
      is_group_.push_back(0);
      none_.push_back(0);
    }
    // A group needs "none" if it can be empty: initially, or after an operator deletes a
    // member without (always) adding another member.
    std::vector<char> needs_none(t.variables.size(), 0);
    for (std::size_t v = 0; v < t.variables.size(); ++v) {
      if (!is_group_[v]) continue;
      bool any = false;
      for (int a : t.variables[v].atom) any = any || init[a];
      if (!any) needs_none[v] = 1;
    }
    for (const auto& op : gt_.ops)
      for (const auto& e : op.effects)
        if (!e.add && is_group_[var_of_[e.atom]] && !covered_delete(op, e))
          needs_none[var_of_[e.atom]] = 1;
    for (std::size_t v = 0; v < t.variables.size(); ++v)
      if (needs_none[v]) {
        none_[v] = static_cast<int>(t.variables[v].values.size());
        t.variables[v].values.push_back("none");
        t.variables[v].atom.push_back(-1);
      }
    t.atom_var.resize(n);
    t.atom_value.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      t.atom_var[a] = static_cast<std::uint32_t>(var_of_[a]);
      t.atom_value[a] = static_cast<std::uint32_t>(value_of_[a]);
    }
    t.initial.assign(t.variables.size(), 0);
    for (std::size_t v = 0; v < t.variables.size(); ++v)
      if (is_group_[v] && none_[v] >= 0) t.initial[v] = static_cast<std::uint32_t>(none_[v]);
    for (int a : gt_.init) t.initial[var_of_[a]] = static_cast<std::uint32_t>(value_of_[a]);
  }

  /// A delete of a group member is implied when another member of the same group is added
  /// whenever the delete fires.
  bool covered_delete(const detail::GOperator& op, const detail::GEffect& del) const {
    for (const auto& e : op.effects)
      if (e.add && e.atom != del.atom && var_of_[e.atom] == var_of_[del.atom] &&
          std::includes(del.cond.begin(), del.cond.end(), e.cond.begin(), e.cond.end()))
        return true;
    return false;
  }

  Literal literal(int lit) const {
    int a = lit_atom(lit);
    Literal l;
    l.var = static_cast<std::uint32_t>(var_of_[a]);
    if (!is_group_[var_of_[a]]) {
      l.value = lit_negated(lit) ? 0 : 1;
      l.positive = true;
    } else {
      l.value = static_cast<std::uint32_t>(value_of_[a]);
      l.positive = !lit_negated(lit);
    }
    return l;
  }

  /// Sorts and simplifies a conjunction; false if it is unsatisfiable.
  static bool simplify(std::vector<Literal>& c) {
    std::sort(c.begin(), c.end(), lit_less);
    c.erase(std::unique(c.begin(), c.end(), lit_eq), c.end());
    std::vector<Literal> out;
    for (std::size_t i = 0; i < c.size();) {
      std::size_t j = i;
      while (j < c.size() && c[j].var == c[i].var) ++j;
      const Literal* pos = nullptr;
      for (std::size_t k = i; k < j; ++k)
        if (c[k].positive) {
          if (pos && pos->value != c[k].value) return false;
          pos = &c[k];
        }
      if (pos) {
        for (std::size_t k = i; k < j; ++k)
          if (!c[k].positive && c[k].value == pos->value) return false;
        out.push_back(*pos);
      } else {
        out.insert(out.end(), c.begin() + static_cast<std::ptrdiff_t>(i),
                   c.begin() + static_cast<std::ptrdiff_t>(j));
      }
      i = j;
    }
    c = std::move(out);
    return true;
  }

  /// Is literal l implied by / contradicted by the simplified conjunction c?
  static bool implied(const std::vector<Literal>& c, const Literal& l) {
    for (const auto& x : c) {
      if (x.var != l.var) continue;
      if (x.positive && l.positive) return x.value == l.value;
      if (x.positive && !l.positive) return x.value != l.value;
      if (!x.positive && !l.positive && x.value == l.value) return true;
    }
    return false;
  }

  void encode_operators(Task& t) {
    std::size_t done = 0;
    for (const auto& op : gt_.ops) {
      if ((++done & 0xfff) == 0) opt_.deadline.check("PDDL encoding");
      Operator o;
      o.name = d_.actions[op.action].name;
      for (int a : op.args) o.args.push_back(p_.objects[a].name);
      o.disjunct = op.disjunct;
      o.disjuncts = op.disjuncts;
      o.cost = op.cost;
      for (int l : op.pre) o.precondition.push_back(literal(l));
      if (!simplify(o.precondition)) continue;  // mutually exclusive atoms required
      for (const auto& e : op.effects) {
        std::vector<std::vector<Literal>> conds;
        std::vector<Literal> base;
        for (int l : e.cond) base.push_back(literal(l));
        std::uint32_t var = static_cast<std::uint32_t>(var_of_[e.atom]);
        std::uint32_t value;
        if (e.add) {
          value = static_cast<std::uint32_t>(value_of_[e.atom]);
          conds.push_back(base);
        } else if (!is_group_[var]) {
          value = 0;
          conds.push_back(base);
        } else {
          if (covered_delete(op, e)) continue;
          value = static_cast<std::uint32_t>(none_[var]);
          // Only if the deleted atom holds, and not when another member is added.
          base.push_back(Literal{var, static_cast<std::uint32_t>(value_of_[e.atom]), true});
          conds.push_back(base);
          for (const auto& a : op.effects) {
            if (!a.add || var_of_[a.atom] != static_cast<int>(var)) continue;
            std::vector<std::vector<Literal>> next;
            for (const auto& c : conds) {
              std::vector<Literal> with_add = c;
              for (int l : a.cond) with_add.push_back(literal(l));
              std::vector<Literal> tmp = with_add;
              if (!simplify(tmp)) {  // the add can't fire together with this delete
                next.push_back(c);
                continue;
              }
              for (int l : a.cond) {
                Literal x = literal(l);
                Literal neg = x;
                if (is_group_[x.var]) {
                  neg.positive = !x.positive;
                } else {
                  neg.value = 1 - x.value;
                }
                std::vector<Literal> n = c;
                n.push_back(neg);
                next.push_back(std::move(n));
              }
            }
            conds = std::move(next);
          }
        }
        for (auto& c : conds) {
          std::vector<Literal> cond;
          bool dead = false;
          std::vector<Literal> all = o.precondition;
          all.insert(all.end(), c.begin(), c.end());
          if (!simplify(all)) dead = true;
          if (dead) continue;
          for (const auto& l : c)
            if (!implied(o.precondition, l)) cond.push_back(l);
          if (!simplify(cond)) continue;
          // No-op: the variable already has the value (by precondition or condition).
          Literal target{var, value, true};
          if (implied(o.precondition, target) || implied(cond, target)) continue;
          o.effects.push_back(Effect{std::move(cond), var, value});
        }
      }
      std::sort(o.effects.begin(), o.effects.end(), [](const Effect& a, const Effect& b) {
        if (a.var != b.var) return a.var < b.var;
        if (a.value != b.value) return a.value < b.value;
        return std::lexicographical_compare(a.condition.begin(), a.condition.end(),
                                            b.condition.begin(), b.condition.end(), lit_less);
      });
      o.effects.erase(std::unique(o.effects.begin(), o.effects.end(),
                                  [](const Effect& a, const Effect& b) {
                                    return a.var == b.var && a.value == b.value &&
                                           std::equal(a.condition.begin(), a.condition.end(),
                                                      b.condition.begin(), b.condition.end(),
                                                      lit_eq);
                                  }),
                      o.effects.end());
      if (o.effects.empty() && !opt_.keep_noop_operators && !op.waits) continue;
      t.operators.push_back(std::move(o));
    }
  }
};

}  // namespace

Task translate_text(const std::string& domain_text, const std::string& problem_text,
                    const TranslateOptions& options, const std::string& domain_name,
                    const std::string& problem_name) {
  detail::Domain d = detail::parse_domain(domain_text, domain_name);
  detail::Problem p = detail::parse_problem(problem_text, problem_name, d, options.facts);
  options.deadline.check("PDDL parsing");
  GroundTask gt = detail::ground(d, p, options);
  options.deadline.check("PDDL grounding");
  return Encoder(d, p, gt, options).run();
}

std::vector<std::string> domain_functions(const std::string& domain_path) {
  std::vector<std::string> names;
  for (const auto& f : detail::parse_domain(read_file(domain_path), domain_path).functions)
    names.push_back(f.name);
  return names;
}

Task translate(const std::string& domain_path, const std::string& problem_path,
               const TranslateOptions& options) {
  const std::string domain = read_file(domain_path);  // domain first: its error comes first
  const std::string problem = read_file(problem_path);
  return translate_text(domain, problem, options, domain_path, problem_path);
}

GroundAtom parse_fact(const std::string& fact) {
  auto bad = [&]() {
    return Error(ErrorKind::usage,
                 "fact '" + fact + "' is not a ground atom (write pred(a,b) or (pred a b))");
  };
  std::string f;
  for (char c : fact)
    f += std::isspace(static_cast<unsigned char>(c))
             ? ' '
             : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto b = f.find_first_not_of(' ');
  if (b == std::string::npos) throw bad();
  f = f.substr(b, f.find_last_not_of(' ') - b + 1);
  std::vector<std::string> words;
  auto split = [&](const std::string& text, char sep) {
    std::string w;
    for (char c : text) {
      if (c == sep || c == ' ') {
        if (!w.empty()) words.push_back(w), w.clear();
      } else {
        w += c;
      }
    }
    if (!w.empty()) words.push_back(w);
  };
  if (f.front() == '(') {  // (pred a b)
    if (f.back() != ')') throw bad();
    split(f.substr(1, f.size() - 2), ' ');
  } else if (auto open = f.find('('); open != std::string::npos) {  // pred(a,b)
    if (f.back() != ')') throw bad();
    words.push_back(f.substr(0, open));
    split(f.substr(open + 1, f.size() - open - 2), ',');
  } else {  // pred (0-ary)
    split(f, ' ');
  }
  if (words.empty()) throw bad();
  for (const auto& w : words)
    if (w.empty() || w.find_first_of("(),;?") != std::string::npos) throw bad();
  GroundAtom atom;
  atom.predicate = words[0];
  atom.args.assign(words.begin() + 1, words.end());
  return atom;
}

std::pair<std::string, double> parse_numeric_assignment(const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    throw Error(ErrorKind::usage, "expected NAME=VALUE, got '" + assignment + "'");
  std::string name;
  for (char c : assignment.substr(0, eq))
    if (!std::isspace(static_cast<unsigned char>(c)))
      name.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  std::string value = assignment.substr(eq + 1);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  while (used < value.size() && std::isspace(static_cast<unsigned char>(value[used]))) ++used;
  if (used == 0 || used != value.size())
    throw Error(ErrorKind::usage, "expected a number after '=' in '" + assignment + "'");
  if (name.empty()) throw Error(ErrorKind::usage, "empty name in '" + assignment + "'");
  return {name, v};
}

}  // namespace quasar::pddl
