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
    const dd::Bdd care = care_set();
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
    dfa.set_initial(state_of(w_.var(root) & care));
    for (std::uint32_t i = 0; i < states.size(); ++i) {
      deadline_.check("LTLf translation");
      // Every successor is taken modulo the care set (see care_set), so states that
      // differ only on impossible atom valuations are one state.
      const dd::Bdd step = w_.vector_compose(states[i], sub) & care;
      cut_memo_.clear();
      const auto& succ = cut(step);
      for (const auto& [q, g] : succ) {
        // The sub-BDDs of one cut are distinct, hence so are their states.
        std::uint32_t t = state_of(q);
        dfa.add_new_edge(i, t, g);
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

  // Conservative syntactic implication f -> g at every position of a finite non-empty
  // trace (false = unknown). Memoized; recursion only into strict subformulas.
  bool implies(Formula f, Formula g) {
    if (f == g || s_.kind(g) == Kind::tt || s_.kind(f) == Kind::ff) return true;
    const std::uint64_t key = (std::uint64_t{f.id} << 32) | g.id;
    auto it = implies_memo_.find(key);
    if (it != implies_memo_.end()) return it->second;
    const bool r = implies_uncached(f, g);
    implies_memo_.emplace(key, r);
    return r;
  }

  bool implies_uncached(Formula f, Formula g) {
    const Kind kf = s_.kind(f), kg = s_.kind(g);
    const auto& a = s_.children(f);
    const auto& b = s_.children(g);
    auto all_of = [&](const std::vector<Formula>& v, auto pred) {
      return std::all_of(v.begin(), v.end(), pred);
    };
    auto any_of = [&](const std::vector<Formula>& v, auto pred) {
      return std::any_of(v.begin(), v.end(), pred);
    };
    // Exact decompositions first.
    if (kf == Kind::or_) return all_of(a, [&](Formula x) { return implies(x, g); });
    if (kg == Kind::and_) return all_of(b, [&](Formula y) { return implies(f, y); });
    if (kf == Kind::and_ && any_of(a, [&](Formula x) { return implies(x, g); })) return true;
    if (kg == Kind::or_ && any_of(b, [&](Formula y) { return implies(f, y); })) return true;
    // f holds now only if one of its "now" parts does: a U b and a W b give a | b; a R b
    // and a M b give b; G a gives a.
    switch (kf) {
      case Kind::until:
      case Kind::weak_until:
        if (implies(a[0], g) && implies(a[1], g)) return true;
        break;
      case Kind::release:
      case Kind::strong_release:
        if (implies(a[1], g)) return true;
        break;
      case Kind::globally:
        if (implies(a[0], g)) return true;
        break;
      default:
        break;
    }
    switch (kg) {
      case Kind::not_:
        return kf == Kind::not_ && implies(b[0], a[0]);
      case Kind::next:
        return kf == Kind::next && implies(a[0], b[0]);
      case Kind::weak_next:
        return (kf == Kind::next || kf == Kind::weak_next) && implies(a[0], b[0]);
      case Kind::finally:
        // b now, or later: X h, F h, h U b' with h resp. b' implying F b / b.
        if (implies(f, b[0])) return true;
        if (kf == Kind::next) return implies(a[0], g);
        if (kf == Kind::finally || kf == Kind::until || kf == Kind::strong_release)
          return implies(a[kf == Kind::finally ? 0 : 1], b[0]);
        return false;
      case Kind::globally:
        return kf == Kind::globally && implies(a[0], b[0]);
      case Kind::until:
      case Kind::weak_until:
        // b now; or the same operator (U also implies W) with stronger operands.
        if (implies(f, b[1])) return true;
        if (kf == Kind::until || (kg == Kind::weak_until && kf == Kind::weak_until))
          return implies(a[0], b[0]) && implies(a[1], b[1]);
        if (kg == Kind::weak_until && kf == Kind::globally) return implies(a[0], b[0]);
        return false;
      case Kind::release:
      case Kind::strong_release:
        // a & b now; or the same operator (M also implies R) with stronger operands.
        if (implies(f, b[0]) && implies(f, b[1])) return true;
        if (kf == Kind::strong_release || (kg == Kind::release && kf == Kind::release))
          return implies(a[0], b[0]) && implies(a[1], b[1]);
        if (kg == Kind::release && kf == Kind::globally) return implies(a[0], b[1]);
        return false;
      default:
        return false;
    }
  }

  // The care set: a conjunction of implications x -> y between atoms that hold on every
  // trace (S(θ) -> S(θ') and S(θ) -> W(θ') and W(θ) -> W(θ') when θ -> θ'; W never implies
  // S because of the empty rest). A state q and q & care accept the same traces, and
  // q & care is canonical for the class of q modulo the care set, so progression
  // explores the Boolean-equivalent-modulo-implications states once: a U (b U c) has the
  // raw states S(a U (b U c)) | S(b U c) and S(a U (b U c)) as one. Bounded in size
  // because only its value as a reduction matters (any subset is sound).
  dd::Bdd care_set() {
    dd::Bdd c = w_.bdd_true();
    constexpr std::size_t kMaxCareNodes = 4096;
    for (const auto& x : atoms_)
      for (const auto& y : atoms_) {
        if (x.var == y.var || (!x.strong && y.strong)) continue;
        if (!implies(x.f, y.f)) continue;
        deadline_.check("LTLf translation");
        dd::Bdd next = c & (w_.nvar(x.var) | w_.var(y.var));
        if (w_.node_count(next) > kMaxCareNodes) continue;
        c = next;
      }
    return c;
  }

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
    // Levels, not Var indices: the propositions occupy the top num_props_ levels of the
    // private manager (created first; it never reorders, or the cut would be wrong).
    if (f.is_const() || w_.level_of(f.top_var()) >= num_props_) {
      out.emplace_back(f, w_.bdd_true());
    } else {
      const dd::Var v = f.top_var();
      const dd::Bdd pv = w_.var(v), nv = w_.nvar(v);
      // Copies: the recursive calls may rehash cut_memo_.
      const Succ hi = cut(f.high());
      const Succ lo = cut(f.low());
      std::unordered_map<std::uint64_t, std::size_t> at;
      at.reserve(hi.size() + lo.size());
      auto add = [&](const dd::Bdd& q, const dd::Bdd& g) {
        auto [slot, fresh] = at.emplace(q.id(), out.size());
        if (fresh)
          out.emplace_back(q, g);
        else
          out[slot->second].second |= g;
      };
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
  std::unordered_map<std::uint64_t, bool> implies_memo_;
  std::unordered_map<std::uint64_t, Succ> cut_memo_;
};

// One formula, translated as a whole, then minimized.
Dfa translate_direct(const FormulaStore& store, Formula f, dd::Manager& work,
                     const std::vector<dd::Var>& ap_var, const std::vector<std::string>& props,
                     const std::vector<dd::Var>& work_vars, const Deadline& deadline) {
  NativeTranslator nt(store, work, ap_var, props.size(), deadline);
  Dfa raw = nt.run(f, props, work_vars);
  return minimize(raw, deadline);
}

// The same language without the empty word (LTLf traces are non-empty): when the initial
// state accepts (after a complement or an equivalence), give the automaton a fresh,
// rejecting initial state with the old initial state's edges.
Dfa without_empty_word(const Dfa& d, const Deadline& deadline) {
  if (!d.accepting(d.initial())) return d.num_states() ? minimize(d, deadline) : d;
  Dfa out(d.manager(), d.propositions(), d.prop_vars());
  for (std::uint32_t s = 0; s < d.num_states(); ++s) out.add_state(d.accepting(s));
  const std::uint32_t init = out.add_state(false);
  for (std::uint32_t s = 0; s < d.num_states(); ++s)
    for (const auto& e : d.edges(s)) out.add_edge(s, e.target, e.guard);
  for (const auto& e : d.edges(d.initial())) out.add_edge(init, e.target, e.guard);
  out.set_initial(init);
  return minimize(out, deadline);
}

// The same language plus the empty word: a fresh, accepting initial state with the old
// initial state's edges (the old one may be re-entered later and must keep rejecting).
Dfa with_empty_word(const Dfa& d, const Deadline& deadline) {
  Dfa out(d.manager(), d.propositions(), d.prop_vars());
  for (std::uint32_t s = 0; s < d.num_states(); ++s) out.add_state(d.accepting(s));
  const std::uint32_t init = out.add_state(true);
  for (std::uint32_t s = 0; s < d.num_states(); ++s)
    for (const auto& e : d.edges(s)) out.add_edge(s, e.target, e.guard);
  for (const auto& e : d.edges(d.initial())) out.add_edge(init, e.target, e.guard);
  out.set_initial(init);
  return minimize(out, deadline);
}

// On minimal DFAs (BFS order, initial state 0): the empty language has no accepting
// state; "every non-empty trace" is the rejecting initial state leading to an accepting
// sink on every letter.
bool accepts_nothing(const Dfa& d) {
  return d.num_accepting() == 0;
}

bool accepts_every_nonempty(const Dfa& d) {
  if (d.num_states() != 2 || d.accepting(0) || !d.accepting(1)) return false;
  for (std::uint32_t s = 0; s < 2; ++s)
    for (const auto& e : d.edges(s))
      if (e.target != 1) return false;
  return true;
}

// Boolean structure at the top is handled on minimal DFAs (complement, products minimized
// after every step, smallest operands first); temporal subformulas are translated directly.
// Conjunctions of many small temporal constraints (most benchmark formulas) stay small this
// way, where one direct translation may explore many states that minimize to few.
Dfa translate_compositional(const FormulaStore& store, Formula f, dd::Manager& work,
                            const std::vector<dd::Var>& ap_var,
                            const std::vector<std::string>& props,
                            const std::vector<dd::Var>& work_vars, const Deadline& deadline) {
  auto rec = [&](Formula g) {
    return translate_compositional(store, g, work, ap_var, props, work_vars, deadline);
  };
  const auto& k = store.children(f);
  switch (store.kind(f)) {
    case Kind::not_:
      return without_empty_word(complement(rec(k[0])), deadline);
    case Kind::xor_:
      return minimize(product(rec(k[0]), rec(k[1]), BoolOp::xor_, deadline), deadline);
    case Kind::equiv:
      return without_empty_word(product(rec(k[0]), rec(k[1]), BoolOp::equiv, deadline), deadline);
    case Kind::and_:
    case Kind::or_: {
      const BoolOp op = store.kind(f) == Kind::and_ ? BoolOp::and_ : BoolOp::or_;
      // Operands smallest first, stopping at an absorbing one (an empty language under &,
      // every non-empty trace under |): "A -> B" with an unsatisfiable assumption A is
      // true however large B's automaton would be.
      std::vector<std::pair<std::size_t, Formula>> order;
      for (Formula c : k) order.emplace_back(store.dag_size(c), c);
      std::stable_sort(order.begin(), order.end(),
                       [](const auto& x, const auto& y) { return x.first < y.first; });
      std::vector<Dfa> parts;
      for (const auto& [size, c] : order) {
        Dfa d = rec(c);
        if (op == BoolOp::and_ ? accepts_nothing(d) : accepts_every_nonempty(d)) return d;
        // The neutral element changes nothing.
        if (op == BoolOp::and_ ? accepts_every_nonempty(d) : accepts_nothing(d)) continue;
        parts.push_back(std::move(d));
      }
      if (parts.empty()) return rec(op == BoolOp::and_ ? store.tt() : store.ff());
      // Always combine the two smallest.
      auto bigger = [](const Dfa& x, const Dfa& y) { return x.num_states() > y.num_states(); };
      while (parts.size() > 1) {
        std::sort(parts.begin(), parts.end(), bigger);
        Dfa x = std::move(parts.back());
        parts.pop_back();
        Dfa y = std::move(parts.back());
        parts.pop_back();
        Dfa xy = minimize(product(x, y, op, deadline), deadline);
        if (op == BoolOp::and_ ? accepts_nothing(xy) : accepts_every_nonempty(xy)) return xy;
        parts.push_back(std::move(xy));
      }
      return std::move(parts[0]);
    }
    default:
      return translate_direct(store, f, work, ap_var, props, work_vars, deadline);
  }
}

}  // namespace

EmptyTrace parse_empty_trace(std::string_view name) {
  if (name == "reject") return EmptyTrace::reject;
  if (name == "accept") return EmptyTrace::accept;
  throw Error(ErrorKind::usage,
              detail::cat({"unknown empty-trace mode '", name, "' (accept, reject)"}));
}

bool holds_on_empty_trace(const FormulaStore& store, Formula f) {
  const auto& k = store.children(f);
  switch (store.kind(f)) {
    case Kind::ff:
    case Kind::ap:
    case Kind::next:
    case Kind::finally:
    case Kind::until:
    case Kind::strong_release:
      return false;
    case Kind::tt:
    case Kind::weak_next:
    case Kind::globally:
    case Kind::release:
    case Kind::weak_until:
      return true;
    case Kind::not_:
      return !holds_on_empty_trace(store, k[0]);
    case Kind::and_:
      return std::all_of(k.begin(), k.end(),
                         [&](Formula c) { return holds_on_empty_trace(store, c); });
    case Kind::or_:
      return std::any_of(k.begin(), k.end(),
                         [&](Formula c) { return holds_on_empty_trace(store, c); });
    case Kind::xor_:
      return holds_on_empty_trace(store, k[0]) != holds_on_empty_trace(store, k[1]);
    case Kind::equiv:
      return holds_on_empty_trace(store, k[0]) == holds_on_empty_trace(store, k[1]);
  }
  return false;
}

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
    Dfa d = mona_to_dfa(parse_mona_output(out, options.deadline), mgr, props, target_vars, names,
                        options.deadline);
    // MONA keeps only strings on which position 0 exists once the formula mentions it, so
    // it never accepts the empty string: the empty trace is added here, as natively.
    if (options.empty_trace == EmptyTrace::accept && holds_on_empty_trace(store, f))
      d = with_empty_word(d, options.deadline);
    return d;
  }

  // Native: propositions are the top variables of a private manager, atoms below them.
  // Small initial tables: most task formulas need a few hundred nodes, and allocating the
  // default tables costs more than the translation (the store and cache grow on demand).
  dd::Options wo;
  wo.initial_nodes = std::size_t{1} << 12;
  wo.cache_entries = std::size_t{1} << 14;
  dd::Manager work(wo);
  work.set_deadline(options.deadline);
  std::vector<dd::Var> work_vars = work.new_vars(props.size());
  std::vector<dd::Var> ap_var(store.props().size(), kNoVar);
  for (std::size_t a = 0; a < store.props().size(); ++a) {
    auto it = pos.find(store.props()[a]);
    if (it != pos.end()) ap_var[a] = work_vars[it->second];
  }
  Dfa min =
      options.compositional
          ? translate_compositional(store, f, work, ap_var, props, work_vars, options.deadline)
          : translate_direct(store, f, work, ap_var, props, work_vars, options.deadline);
  if (options.empty_trace == EmptyTrace::accept && holds_on_empty_trace(store, f))
    min = with_empty_word(min, options.deadline);
  return transfer(min, mgr, target_vars);
}

Dfa translate(std::string_view formula, dd::Manager& mgr, const TranslateOptions& options) {
  FormulaStore store;
  Formula f = parse(store, formula);
  return translate(store, f, mgr, options);
}

}  // namespace quasar::ltlf
