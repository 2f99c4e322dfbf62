#include "ltlf/translate.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <unordered_map>

#include "common/error.hpp"
#include "ltlf/mona.hpp"
#include "ltlf/parser.hpp"
#include "ltlf/strcat.hpp"

namespace quasar::ltlf {

Backend parse_backend(std::string_view name) {
  if (name == "native") return Backend::native;
  if (name == "mona") return Backend::mona;
  throw Error(ErrorKind::usage,
              "unknown LTLf backend '" + std::string(name) + "' (expected native or mona)");
}

const char* backend_name(Backend b) {
  return b == Backend::native ? "native" : "mona";
}

namespace {

constexpr dd::Var kNoVar = std::numeric_limits<dd::Var>::max();

class NativeTranslator {
 public:
  NativeTranslator(const FormulaStore& s, dd::Manager& w, std::vector<dd::Var> ap_var,
                   std::size_t num_props, const Deadline& deadline)
      : s_(s), w_(w), ap_var_(std::move(ap_var)), num_props_(num_props), deadline_(deadline) {}

  // Builds the (unminimized, complete) DFA in the private manager.
  Dfa run(Formula f, const std::vector<std::string>& props, const std::vector<dd::Var>& prop_vars) {
    const dd::Var root = atom(f, true);
    // Close the atom set: computing a progression may discover new atoms.
    std::vector<std::pair<dd::Var, dd::Bdd>> subst;
    for (std::size_t i = 0; i < atoms_.size(); ++i) {
      deadline_.check("LTLf translation");
      dd::Bdd p = prog(atoms_[i].f);
      subst.emplace_back(atoms_[i].var, p);
    }
    const dd::Substitution sub = w_.substitution(subst);
    std::vector<dd::Var> avars;
    std::vector<bool> end_values;
    for (const auto& a : atoms_) {
      avars.push_back(a.var);
      end_values.push_back(!a.strong);
    }
    std::unique_ptr<bool[]> endv(new bool[end_values.size() + 1]);
    for (std::size_t i = 0; i < end_values.size(); ++i) endv[i] = end_values[i];
    const dd::Bdd end_cube = w_.cube(avars, std::span<const bool>(endv.get(), end_values.size()));

    Dfa dfa(w_, props, prop_vars);
    std::vector<dd::Bdd> states;
    std::unordered_map<std::uint64_t, std::uint32_t> index;
    auto state_of = [&](const dd::Bdd& q) {
      auto it = index.find(q.id());
      if (it != index.end()) return it->second;
      const bool acc = w_.cofactor(q, end_cube).is_true();
      std::uint32_t id = dfa.add_state(acc);
      states.push_back(q);
      index.emplace(q.id(), id);
      return id;
    };
    dfa.set_initial(state_of(w_.var(root)));
    for (std::uint32_t i = 0; i < states.size(); ++i) {
      deadline_.check("LTLf translation");
      const dd::Bdd step = w_.vector_compose(states[i], sub);
      cut_memo_.clear();
      const auto& succ = cut(step);
      for (const auto& [q, g] : succ) {
        std::uint32_t t = state_of(q);
        dfa.add_edge(i, t, g);
      }
    }
    cut_memo_.clear();
    return dfa;
  }

 private:
  struct Atom {
    Formula f;
    bool strong;
    dd::Var var;
  };

  dd::Var atom(Formula f, bool strong) {
    const std::uint64_t key = std::uint64_t{f.id} * 2 + (strong ? 1 : 0);
    auto it = atom_of_.find(key);
    if (it != atom_of_.end()) return it->second;
    dd::Var v = w_.new_var();
    atom_of_.emplace(key, v);
    atoms_.push_back(Atom{f, strong, v});
    return v;
  }

  dd::Bdd prog(Formula f) {
    auto it = prog_memo_.find(f.id);
    if (it != prog_memo_.end()) return it->second;
    const auto& k = s_.children(f);
    dd::Bdd r;
    switch (s_.kind(f)) {
      case Kind::ff:
        r = w_.bdd_false();
        break;
      case Kind::tt:
        r = w_.bdd_true();
        break;
      case Kind::ap: {
        const dd::Var v = ap_var_.at(s_.ap_index(f));
        if (v == kNoVar)
          throw Error(ErrorKind::usage, "ltlf: proposition " + s_.props()[s_.ap_index(f)] +
                                            " is not in the alphabet");
        r = w_.var(v);
        break;
      }
      case Kind::not_:
        r = !prog(k[0]);
        break;
      case Kind::and_:
        r = w_.bdd_true();
        for (Formula c : k) r &= prog(c);
        break;
      case Kind::or_:
        r = w_.bdd_false();
        for (Formula c : k) r |= prog(c);
        break;
      case Kind::xor_:
        r = prog(k[0]) ^ prog(k[1]);
        break;
      case Kind::equiv:
        r = prog(k[0]).xnor(prog(k[1]));
        break;
      case Kind::next:
        r = w_.var(atom(k[0], true));
        break;
      case Kind::weak_next:
        r = w_.var(atom(k[0], false));
        break;
      case Kind::finally:
        r = prog(k[0]) | w_.var(atom(f, true));
        break;
      case Kind::globally:
        r = prog(k[0]) & w_.var(atom(f, false));
        break;
      case Kind::until:
        r = prog(k[1]) | (prog(k[0]) & w_.var(atom(f, true)));
        break;
      case Kind::release:
        r = prog(k[1]) & (prog(k[0]) | w_.var(atom(f, false)));
        break;
      case Kind::weak_until:
        r = prog(k[1]) | (prog(k[0]) & w_.var(atom(f, false)));
        break;
      case Kind::strong_release:
        r = prog(k[1]) & (prog(k[0]) | w_.var(atom(f, true)));
        break;
    }
    prog_memo_.emplace(f.id, r);
    return r;
  }

  using Succ = std::vector<std::pair<dd::Bdd, dd::Bdd>>;  // (successor state, guard)

  // The distinct sub-BDDs below the proposition levels, each with the set of letters
  // leading to it.
  const Succ& cut(const dd::Bdd& f) {
    auto it = cut_memo_.find(f.id());
    if (it != cut_memo_.end()) return it->second;
    Succ out;
    if (f.is_const() || f.top_var() >= num_props_) {
      out.emplace_back(f, w_.bdd_true());
    } else {
      const dd::Var v = f.top_var();
      const dd::Bdd pv = w_.var(v), nv = w_.nvar(v);
      auto add = [&out](const dd::Bdd& q, const dd::Bdd& g) {
        for (auto& [q2, g2] : out)
          if (q2 == q) {
            g2 |= g;
            return;
          }
        out.emplace_back(q, g);
      };
      // Copies: the recursive calls may rehash cut_memo_.
      const Succ hi = cut(f.high());
      const Succ lo = cut(f.low());
      for (const auto& [q, g] : hi) add(q, pv & g);
      for (const auto& [q, g] : lo) add(q, nv & g);
    }
    return cut_memo_.emplace(f.id(), std::move(out)).first->second;
  }

  const FormulaStore& s_;
  dd::Manager& w_;
  std::vector<dd::Var> ap_var_;  // by store proposition index
  std::size_t num_props_;
  const Deadline& deadline_;
  std::vector<Atom> atoms_;
  std::unordered_map<std::uint64_t, dd::Var> atom_of_;
  std::unordered_map<std::uint32_t, dd::Bdd> prog_memo_;
  std::unordered_map<std::uint64_t, Succ> cut_memo_;
};

}  // namespace

Dfa translate(const FormulaStore& store, Formula f, dd::Manager& mgr,
              const TranslateOptions& options) {
  std::vector<std::string> props = options.propositions;
  const std::vector<std::string> used = store.propositions(f);
  if (props.empty()) {
    props = used;
  } else {
    std::vector<std::string> sorted = props;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw Error(ErrorKind::usage, "ltlf::translate: a proposition is listed twice");
    for (const auto& u : used)
      if (!std::binary_search(sorted.begin(), sorted.end(), u))
        throw Error(ErrorKind::usage,
                    "ltlf::translate: proposition " + u + " of the formula is not in the alphabet");
  }
  std::vector<dd::Var> target_vars = options.prop_vars;
  if (target_vars.empty()) {
    for (std::size_t i = 0; i < props.size(); ++i) target_vars.push_back(mgr.new_var());
  } else if (target_vars.size() != props.size()) {
    throw Error(ErrorKind::usage,
                "ltlf::translate: prop_vars must give one variable per proposition");
  }
  // Store proposition index -> position in the alphabet.
  std::unordered_map<std::string, std::size_t> pos;
  for (std::size_t i = 0; i < props.size(); ++i) pos.emplace(props[i], i);

  if (options.backend == Backend::mona) {
    std::vector<std::string> by_store(store.props().size());
    std::vector<std::string> names(props.size());
    for (std::size_t i = 0; i < props.size(); ++i) names[i] = detail::cat({"P", std::to_string(i)});
    for (std::size_t a = 0; a < store.props().size(); ++a) {
      auto it = pos.find(store.props()[a]);
      if (it != pos.end()) by_store[a] = names[it->second];
    }
    const std::string program =
        mona_program(store, f, by_store, names, !options.mona_plain_ltlf2dfa);
    MonaOptions mo;
    mo.mona_path = options.mona_path;
    mo.deadline = options.deadline;
    const std::string out = run_mona(program, mo);
    return mona_to_dfa(parse_mona_output(out), mgr, props, target_vars, names);
  }

  // Native: propositions are the top variables of a private manager, atoms below them.
  dd::Manager work;
  work.set_deadline(options.deadline);
  std::vector<dd::Var> work_vars = work.new_vars(props.size());
  std::vector<dd::Var> ap_var(store.props().size(), kNoVar);
  for (std::size_t a = 0; a < store.props().size(); ++a) {
    auto it = pos.find(store.props()[a]);
    if (it != pos.end()) ap_var[a] = work_vars[it->second];
  }
  NativeTranslator nt(store, work, std::move(ap_var), props.size(), options.deadline);
  Dfa raw = nt.run(f, props, work_vars);
  Dfa min = minimize(raw);
  return transfer(min, mgr, target_vars);
}

Dfa translate(std::string_view formula, dd::Manager& mgr, const TranslateOptions& options) {
  FormulaStore store;
  Formula f = parse(store, formula);
  return translate(store, f, mgr, options);
}

}  // namespace quasar::ltlf
