#include "game/symbolic_game.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <unordered_set>
#include <utility>

#include "common/bits.hpp"
#include "common/cpu_time.hpp"
#include "common/error.hpp"

namespace quasar::game {

SymbolicGame::SymbolicGame(const Arena& arena, const ltlf::Dfa& dfa,
                           std::span<const Proposition> props, TrMode tr, const Deadline& deadline)
    : SymbolicGame(arena, dfa, props, SymbolicGameOptions{tr, RelationForm::framed, {}}, deadline) {
}

SymbolicGame::SymbolicGame(const Arena& arena, const ltlf::Dfa& dfa,
                           std::span<const Proposition> props, const SymbolicGameOptions& options,
                           const Deadline& deadline)
    : tr_(options.tr),
      form_(options.form),
      human_parts_(options.human_parts),
      human_restrict_(options.human_restrict),
      mgr_(&dfa.manager()),
      arena_(&arena),
      dfa_(&dfa) {
  const pddl::Task& task = arena.task;
  if (dfa.num_states() == 0) throw Error(ErrorKind::usage, "symbolic game: empty DFA");
  if (arena.turns == TurnModel::alternating && !arena.human_bound)
    throw Error(ErrorKind::usage, "symbolic game: the alternating turn model needs a human bound");
  if (task.initial.size() != task.variables.size())
    throw Error(ErrorKind::usage, "symbolic game: task has no initial value for every variable");

  for (const auto& v : task.variables) domain_.push_back(std::uint32_t(v.values.size()));
  if (arena.human_bound) domain_.push_back(*arena.human_bound + 1);
  std::uint32_t nbits = 0;
  for (std::uint32_t d : domain_) {
    if (d == 0) throw Error(ErrorKind::usage, "symbolic game: variable with an empty domain");
    first_bit_.push_back(nbits);
    num_bits_.push_back(bits_for(d));
    nbits += num_bits_.back();
  }

  // Variable order: DFA bits (z, zn interleaved) on top, then x/t/y interleaved per bit.
  const std::uint32_t zbits = bits_for(dfa.num_states());
  for (std::uint32_t j = 0; j < zbits; ++j) {
    z_.push_back(mgr_->new_var());
    zn_.push_back(mgr_->new_var());
  }
  x_.resize(nbits);
  t_.resize(nbits);
  y_.resize(nbits);
  for (std::uint32_t b : bit_order(options.order)) {
    x_[b] = mgr_->new_var();
    t_[b] = mgr_->new_var();
    y_[b] = mgr_->new_var();
  }
  x_set_ = mgr_->var_set(x_);
  t_set_ = mgr_->var_set(t_);
  y_set_ = mgr_->var_set(y_);
  z_set_ = mgr_->var_set(z_);
  std::vector<dd::Var> xt = x_;
  xt.insert(xt.end(), t_.begin(), t_.end());
  xt_set_ = mgr_->var_set(xt);
  std::vector<std::pair<dd::Var, dd::Var>> sxt, sxy, szz;
  for (std::uint32_t b = 0; b < nbits; ++b) {
    sxt.emplace_back(x_[b], t_[b]);
    sxt.emplace_back(t_[b], x_[b]);
    sxy.emplace_back(x_[b], y_[b]);
    sxy.emplace_back(y_[b], x_[b]);
  }
  for (std::uint32_t j = 0; j < zbits; ++j) {
    szz.emplace_back(z_[j], zn_[j]);
    szz.emplace_back(zn_[j], z_[j]);
  }
  swap_xt_ = mgr_->permutation(sxt);
  swap_xy_ = mgr_->permutation(sxy);
  swap_zzn_ = mgr_->permutation(szz);

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::uint64_t c0 = process_cpu_us();
  build_dfa(props);
  phase_cpu_us_["dfa"] = process_cpu_us() - c0;
  if (form_ == RelationForm::full) {
    c0 = process_cpu_us();
    build_full_relations(deadline);
    phase_cpu_us_["relations"] = process_cpu_us() - c0;
  } else {
    build_framed_relations(deadline);
  }
  const auto t1 = Clock::now();
  c0 = process_cpu_us();

  std::vector<std::uint32_t> s0(task.initial.begin(), task.initial.end());
  if (arena.human_bound) s0.push_back(*arena.human_bound);
  initial_ = state_cube(s0) & dfa_code(z_, dfa.initial());
  build_reachable(deadline);
  phase_cpu_us_["reach"] = process_cpu_us() - c0;
  const auto us = [](auto d) {
    return std::uint64_t(std::chrono::duration_cast<std::chrono::microseconds>(d).count());
  };
  relations_us_ = us(t1 - t0);
  reach_us_ = us(Clock::now() - t1);
}

std::vector<std::uint32_t> SymbolicGame::bit_order(StateOrder order) const {
  const std::uint32_t nvars = std::uint32_t(domain_.size());
  std::vector<std::uint32_t> out;
  if (order == StateOrder::by_variable) {
    for (std::uint32_t v = 0; v < nvars; ++v)
      for (std::uint32_t i = 0; i < num_bits_[v]; ++i) out.push_back(first_bit_[v] + i);
    return out;
  }
  // Variables of one domain size (the boxes' locations) form a class whose bits are
  // interleaved, MSB first, at the place of the class's first variable; others stay whole.
  // Variable by variable, a relation that compares one box with all others ("destination
  // free") carries the set of the other boxes' places: ~d^(n-1) nodes for n boxes on d
  // places; interleaved it carries which pairs are still equal, but every single-box test
  // spreads over all n boxes' bits. Measured on the IROS'23 worlds (3 boxes on 7–27 places,
  // 2–6 boxes on 10): interleaving pays from d > 4n on (varying_locs/p09: relations 401 k
  // -> 37 k nodes, 5x less CPU) and costs up to 8x below it (varying_boxes/p04).
  std::vector<bool> done(nvars, false);
  for (std::uint32_t v = 0; v < nvars; ++v) {
    if (done[v]) continue;
    std::vector<std::uint32_t> cls;
    for (std::uint32_t u = v; u < nvars; ++u)
      if (!done[u] && domain_[u] == domain_[v]) cls.push_back(u);
    const bool interleave =
        order == StateOrder::interleaved || domain_[v] > 4 * std::uint32_t(cls.size());
    if (!interleave) cls.resize(1);
    for (std::uint32_t u : cls) done[u] = true;
    for (std::uint32_t i = 0; i < num_bits_[v]; ++i)
      for (std::uint32_t u : cls) out.push_back(first_bit_[u] + i);
  }
  return out;
}

const std::vector<dd::Var>& SymbolicGame::copy_vars(Copy c) const {
  switch (c) {
    case Copy::x:
      return x_;
    case Copy::t:
      return t_;
    case Copy::y:
      return y_;
  }
  return x_;
}

dd::Bdd SymbolicGame::eq(Copy c, std::uint32_t var, std::uint32_t value) const {
  if (value >= domain_.at(var)) return mgr_->bdd_false();
  std::vector<dd::Var> vs;
  std::vector<bool> vals;
  put_bits(copy_vars(c), var, value, [&](dd::Var b, bool on) {
    vs.push_back(b);
    vals.push_back(on);
  });
  return mgr_->cube(vs, vals);
}

dd::Bdd SymbolicGame::literal(const View& v, const pddl::Literal& l) const {
  if (l.var >= v.size())
    throw Error(ErrorKind::usage, "symbolic game: literal on an unknown variable");
  dd::Bdd e = eq(v[l.var], l.var, l.value);
  return l.positive ? e : !e;
}

dd::Bdd SymbolicGame::conjunction(const View& v, std::span<const pddl::Literal> lits) const {
  dd::Bdd r = mgr_->bdd_true();
  for (const auto& l : lits) r &= literal(v, l);
  return r;
}

dd::Bdd SymbolicGame::same(Copy from, Copy to, std::uint32_t var) const {
  const auto& f = copy_vars(from);
  const auto& t = copy_vars(to);
  dd::Bdd r = mgr_->bdd_true();
  for (std::uint32_t i = 0; i < num_bits_.at(var); ++i) {
    const std::uint32_t b = first_bit_[var] + i;
    r &= mgr_->var(f[b]).xnor(mgr_->var(t[b]));
  }
  return r;
}

dd::Bdd SymbolicGame::effect_on(const View& from, Copy to, const pddl::Operator& op,
                                std::uint32_t v, bool decrement) const {
  const std::uint32_t ntask = std::uint32_t(arena_->task.variables.size());
  if (v == ntask) {  // the counter
    if (!decrement) return same(from[v], to, v);
    dd::Bdd d = mgr_->bdd_false();
    for (std::uint32_t k = 1; k <= *arena_->human_bound; ++k)
      d |= eq(from[v], v, k) & eq(to, v, k - 1);
    return d;
  }
  // The last effect on v whose condition holds (in the state before the operator) wins; no
  // effect fires -> v keeps its value.
  dd::Bdd rv = same(from[v], to, v);
  for (const auto& e : op.effects) {
    if (e.var != v) continue;
    rv = mgr_->ite(conjunction(from, e.condition), eq(to, v, e.value), rv);
  }
  return rv;
}

std::vector<std::uint32_t> SymbolicGame::write_set(const pddl::Operator& op, bool decrement) const {
  const std::uint32_t ntask = std::uint32_t(arena_->task.variables.size());
  std::vector<std::uint32_t> w;
  for (const auto& e : op.effects) {
    if (e.var >= ntask)
      throw Error(ErrorKind::usage, "symbolic game: effect on an unknown variable");
    w.push_back(e.var);
  }
  if (decrement && arena_->human_bound) w.push_back(ntask);
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

dd::Bdd SymbolicGame::effect_relation(Copy from, Copy to, const pddl::Operator& op,
                                      bool decrement) const {
  const View f = uniform(from);
  const std::vector<std::uint32_t> w = write_set(op, decrement);
  dd::Bdd r = mgr_->bdd_true();
  for (std::uint32_t v = 0; v < domain_.size(); ++v) {
    if (std::binary_search(w.begin(), w.end(), v))
      r &= effect_on(f, to, op, v, decrement);
    else
      r &= same(from, to, v);
  }
  return r;
}

std::vector<dd::Var> SymbolicGame::bits_of(Copy c, std::span<const std::uint32_t> vars) const {
  const auto& cv = copy_vars(c);
  std::vector<dd::Var> out;
  for (std::uint32_t v : vars)
    for (std::uint32_t i = 0; i < num_bits_[v]; ++i) out.push_back(cv[first_bit_[v] + i]);
  return out;
}

dd::Bdd SymbolicGame::dfa_code(const std::vector<dd::Var>& bits, std::uint32_t q) const {
  const std::uint32_t n = std::uint32_t(bits.size());
  dd::Bdd r = mgr_->bdd_true();
  for (std::uint32_t i = 0; i < n; ++i)
    r &= ((q >> (n - 1 - i)) & 1u) ? mgr_->var(bits[i]) : mgr_->nvar(bits[i]);
  return r;
}

void SymbolicGame::build_dfa(std::span<const Proposition> props) {
  const ltlf::Dfa& dfa = *dfa_;
  // Proposition variable -> the BDD of its fact over the x bits.
  std::vector<std::pair<dd::Var, dd::Bdd>> ap;
  for (std::size_t i = 0; i < dfa.propositions().size(); ++i) {
    const std::string& name = dfa.propositions()[i];
    auto it = std::find_if(props.begin(), props.end(),
                           [&](const Proposition& p) { return p.name == name; });
    if (it == props.end())
      throw Error(ErrorKind::usage, "symbolic game: no fact given for proposition '" + name + "'");
    if (it->var >= arena_->task.variables.size())
      throw Error(ErrorKind::usage,
                  "symbolic game: proposition '" + name + "' names an unknown variable");
    ap.emplace_back(dfa.prop_vars()[i], eq(Copy::x, it->var, it->value));
  }
  const dd::Substitution ap_sub = mgr_->substitution(ap);

  const std::uint32_t n = std::uint32_t(z_.size());
  std::vector<dd::Bdd> f(n, mgr_->bdd_false());
  dfa_rel_ = mgr_->bdd_false();
  accepting_ = mgr_->bdd_false();
  for (std::uint32_t q = 0; q < dfa.num_states(); ++q) {
    const dd::Bdd zq = dfa_code(z_, q);
    if (dfa.accepting(q)) accepting_ |= zq;
    for (const auto& e : dfa.edges(q)) {
      const dd::Bdd g = zq & mgr_->vector_compose(e.guard, ap_sub);
      for (std::uint32_t j = 0; j < n; ++j)
        if ((e.target >> (n - 1 - j)) & 1u) f[j] |= g;
      dfa_rel_ |= g & dfa_code(zn_, e.target);
    }
  }
  std::vector<std::pair<dd::Var, dd::Bdd>> zs;
  for (std::uint32_t j = 0; j < n; ++j) zs.emplace_back(z_[j], f[j]);
  dfa_step_ = mgr_->substitution(zs);
}

void SymbolicGame::build_full_relations(const Deadline& deadline) const {
  if (full_built_) return;
  full_built_ = true;
  const pddl::Task& task = arena_->task;
  op_rel_.assign(task.operators.size(), dd::Bdd());
  std::vector<std::uint32_t> robot = arena_->robot_ops;
  std::sort(robot.begin(), robot.end());
  robot.erase(std::unique(robot.begin(), robot.end()), robot.end());
  robot_any_ = mgr_->bdd_false();
  std::map<std::int64_t, std::size_t> by_cost;
  for (std::uint32_t a : robot) {
    deadline.check("building the symbolic transition relation");
    const pddl::Operator& op = task.operators.at(a);
    if (op.cost < 1)
      throw Error(ErrorKind::usage, "symbolic game: robot operator " + op.str() + " has cost < 1");
    dd::Bdd r = conjunction(uniform(Copy::x), op.precondition) &
                effect_relation(Copy::x, Copy::t, op, false);
    op_rel_[a] = r;
    robot_any_ |= r;
    if (tr_ == TrMode::partitioned) {
      relations_.push_back(RobotRelation{r, op.cost, {a}});
    } else {
      auto [it, fresh] = by_cost.emplace(op.cost, relations_.size());
      if (fresh) relations_.push_back(RobotRelation{mgr_->bdd_false(), op.cost, {}});
      relations_[it->second].rel |= r;
      relations_[it->second].ops.push_back(a);
    }
  }

  human_ = mgr_->bdd_false();
  const bool bounded = arena_->human_bound.has_value();
  for (std::uint32_t h : arena_->human_ops) {
    deadline.check("building the symbolic transition relation");
    const pddl::Operator& op = task.operators.at(h);
    dd::Bdd r;
    switch (arena_->turns) {
      case TurnModel::reactive:
        r = conjunction(uniform(Copy::x), op.precondition) &
            conjunction(uniform(Copy::t), op.precondition) &
            effect_relation(Copy::t, Copy::y, op, bounded);
        break;
      case TurnModel::sequential:
        r = conjunction(uniform(Copy::t), op.precondition) &
            effect_relation(Copy::t, Copy::y, op, bounded);
        break;
      case TurnModel::alternating:
        r = conjunction(uniform(Copy::x), op.precondition) &
            effect_relation(Copy::x, Copy::y, op, bounded);
        break;
    }
    human_ |= r;
  }
}

namespace {

bool contains(const std::vector<std::uint32_t>& sorted, std::uint32_t v) {
  return std::binary_search(sorted.begin(), sorted.end(), v);
}

/// OR of many relations as a balanced tree: OR-ing them into one accumulator traverses the
/// growing accumulator once per term (measured: most of the build time on varying_locs/p08).
dd::Bdd or_all(dd::Manager& m, std::vector<dd::Bdd> terms) {
  if (terms.empty()) return m.bdd_false();
  while (terms.size() > 1) {
    std::vector<dd::Bdd> next;
    for (std::size_t i = 0; i + 1 < terms.size(); i += 2) next.push_back(terms[i] | terms[i + 1]);
    if (terms.size() % 2) next.push_back(terms.back());
    terms = std::move(next);
  }
  return terms.front();
}

}  // namespace

void SymbolicGame::build_framed_relations(const Deadline& deadline) {
  const std::uint64_t c_robot = process_cpu_us();
  build_framed_robot(deadline);
  phase_cpu_us_["robot_relations"] = process_cpu_us() - c_robot;
  std::uint64_t human_cpu = 0, merge_cpu = 0;
  // Human operators by write set M.
  const pddl::Task& task = arena_->task;
  const bool bounded = arena_->human_bound.has_value();
  std::map<std::vector<std::uint32_t>, std::vector<std::uint32_t>> human_by_writes;
  for (std::uint32_t h : arena_->human_ops)
    human_by_writes[write_set(task.operators.at(h), bounded)].push_back(h);
  for (FramedGroup& g : groups_) {
    std::uint64_t c = process_cpu_us();
    build_human_parts(g, human_by_writes, deadline);
    human_cpu += process_cpu_us() - c;
    c = process_cpu_us();
    if (human_parts_ != HumanParts::split && g.human.size() >= 2) merge_human_parts(g);
    merge_cpu += process_cpu_us() - c;
    c = process_cpu_us();
    for (HumanPart& h : g.human) {
      if (human_restrict_ == HumanRestrict::conjoin) h.rel &= g.robot;
      if (human_restrict_ == HumanRestrict::simplify) h.rel = mgr_->simplify(h.rel, g.robot);
    }
    human_cpu += process_cpu_us() - c;
  }
  phase_cpu_us_["human_parts"] = human_cpu;
  phase_cpu_us_["human_merge"] = merge_cpu;
}

void SymbolicGame::build_framed_robot(const Deadline& deadline) {
  const pddl::Task& task = arena_->task;
  std::vector<std::uint32_t> robot = arena_->robot_ops;
  std::sort(robot.begin(), robot.end());
  robot.erase(std::unique(robot.begin(), robot.end()), robot.end());
  op_group_.assign(task.operators.size(), ~0u);
  const View vx = uniform(Copy::x);

  // Robot relations R(x, t_W), grouped by write set W (and cost, per_cost).
  std::map<std::vector<std::uint32_t>, std::uint32_t> group_index;
  std::map<std::pair<std::uint32_t, std::int64_t>, std::size_t> by_cost;
  std::vector<std::vector<dd::Bdd>> terms;  // per framed relation (per_cost: OR-ed below)
  for (std::uint32_t a : robot) {
    deadline.check("building the symbolic transition relation");
    const pddl::Operator& op = task.operators.at(a);
    if (op.cost < 1)
      throw Error(ErrorKind::usage, "symbolic game: robot operator " + op.str() + " has cost < 1");
    std::vector<std::uint32_t> w = write_set(op, false);
    auto [git, gnew] = group_index.emplace(w, std::uint32_t(groups_.size()));
    if (gnew) {
      FramedGroup g;
      g.writes = w;
      groups_.push_back(std::move(g));
    }
    const std::uint32_t gi = git->second;
    op_group_[a] = gi;
    dd::Bdd r = conjunction(vx, op.precondition);
    for (std::uint32_t v : w) r &= effect_on(vx, Copy::t, op, v, false);
    if (tr_ == TrMode::partitioned) {
      framed_.push_back(FramedRelation{r, gi, op.cost, {a}});
    } else {
      auto [it, fresh] = by_cost.emplace(std::make_pair(gi, op.cost), framed_.size());
      if (fresh) {
        framed_.push_back(FramedRelation{mgr_->bdd_false(), gi, op.cost, {}});
        terms.emplace_back();
      }
      terms[it->second].push_back(r);
      framed_[it->second].ops.push_back(a);
    }
  }
  for (std::size_t i = 0; i < terms.size(); ++i)
    framed_[i].rel = or_all(*mgr_, std::move(terms[i]));
  std::vector<std::vector<dd::Bdd>> per_group(groups_.size());
  for (const FramedRelation& r : framed_) per_group[r.group].push_back(r.rel);
  for (std::size_t gi = 0; gi < groups_.size(); ++gi)
    groups_[gi].robot = or_all(*mgr_, std::move(per_group[gi]));
}

dd::Bdd SymbolicGame::human_pre(const View& base, const pddl::Operator& op) const {
  if (arena_->turns == TurnModel::reactive)
    return conjunction(uniform(Copy::x), op.precondition) & conjunction(base, op.precondition);
  return conjunction(base, op.precondition);  // sequential: base = t; alternating: base = x
}

void SymbolicGame::build_human_parts(
    FramedGroup& g, const std::map<std::vector<std::uint32_t>, std::vector<std::uint32_t>>& ops,
    const Deadline& deadline) {
  const pddl::Task& task = arena_->task;
  const bool bounded = arena_->human_bound.has_value();
  const View vx = uniform(Copy::x);
  g.t_bits = mgr_->var_set(bits_of(Copy::t, g.writes));
  g.x_bits = mgr_->var_set(bits_of(Copy::x, g.writes));
  std::vector<std::pair<dd::Var, dd::Var>> xt, tx;
  for (std::uint32_t v : g.writes)
    for (std::uint32_t i = 0; i < num_bits_[v]; ++i) {
      xt.emplace_back(x_[first_bit_[v] + i], t_[first_bit_[v] + i]);
      tx.emplace_back(t_[first_bit_[v] + i], x_[first_bit_[v] + i]);
    }
  g.x_to_t = mgr_->permutation(xt);
  g.t_to_x = mgr_->permutation(tx);
  // The state after the robot: t on W, x elsewhere. The human reads (and, except in the
  // alternating model, acts on) it.
  View after_robot = vx;
  for (std::uint32_t v : g.writes) after_robot[v] = Copy::t;
  const View base = arena_->turns == TurnModel::alternating ? vx : after_robot;
  for (const auto& [m, hops] : ops) {
    deadline.check("building the symbolic transition relation");
    HumanPart part;
    part.writes = m;
    std::vector<dd::Bdd> hterms;
    for (std::uint32_t h : hops) {
      const pddl::Operator& op = task.operators.at(h);
      dd::Bdd r = human_pre(base, op);
      for (std::uint32_t v : m) r &= effect_on(base, Copy::y, op, v, bounded);
      hterms.push_back(r);
    }
    part.rel = or_all(*mgr_, std::move(hterms));
    finish_part(g, base, part);
    g.human.push_back(std::move(part));
  }
}

void SymbolicGame::merge_human_parts(FramedGroup& g) {
  // One part per human write set quantifies few bits but costs one pre-image each; one
  // merged part (the others' variables framed: y = base) costs one. Which is cheaper
  // depends on the world (many boxes, few locations: merged; the reverse: split), so
  // `automatic` merges four or more parts and otherwise keeps the smaller diagrams.
  View base = uniform(Copy::x);
  if (arena_->turns != TurnModel::alternating)
    for (std::uint32_t v : g.writes) base[v] = Copy::t;
  std::vector<std::uint32_t> all;
  std::vector<dd::Bdd> roots;
  for (const HumanPart& h : g.human) {
    all.insert(all.end(), h.writes.begin(), h.writes.end());
    roots.push_back(h.rel);
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::vector<dd::Bdd> framed;
  for (const HumanPart& h : g.human) {
    dd::Bdd r = h.rel;
    for (std::uint32_t v : all)
      if (!contains(h.writes, v)) r &= same(base[v], Copy::y, v);
    framed.push_back(r);
  }
  HumanPart merged;
  merged.writes = all;
  merged.rel = or_all(*mgr_, std::move(framed));
  // With four or more parts (boxes) the merged one was faster on every IROS'23 world even
  // where its diagram is larger (varying_boxes p02–p04: 1.2–2.5x less attractor time).
  const bool keep_split = human_parts_ == HumanParts::automatic && g.human.size() < 4 &&
                          mgr_->node_count(merged.rel) > mgr_->node_count(roots);
  if (keep_split) return;
  finish_part(g, base, merged);
  g.human.clear();
  g.human.push_back(std::move(merged));
}

void SymbolicGame::finish_part(const FramedGroup& g, const View& base, HumanPart& part) const {
  const std::uint32_t nvars = std::uint32_t(domain_.size());
  // Response state: y on M, the base elsewhere.
  View succ = base;
  for (std::uint32_t v : part.writes) succ[v] = Copy::y;
  std::vector<std::pair<dd::Var, dd::Var>> to_succ, to_x;
  std::vector<dd::Var> quant;
  for (std::uint32_t v = 0; v < nvars; ++v) {
    const auto& sv = copy_vars(succ[v]);
    for (std::uint32_t i = 0; i < num_bits_[v]; ++i) {
      const std::uint32_t b = first_bit_[v] + i;
      if (succ[v] != Copy::x) {
        to_succ.emplace_back(x_[b], sv[b]);
        to_x.emplace_back(sv[b], x_[b]);
        quant.push_back(x_[b]);
      }
      // A t bit of W that the response overwrote (or, alternating, never reads).
      if (contains(g.writes, v) && succ[v] != Copy::t) quant.push_back(t_[b]);
    }
  }
  part.y_bits = mgr_->var_set(bits_of(Copy::y, part.writes));
  part.x_to_succ = mgr_->permutation(to_succ);
  part.succ_to_x = mgr_->permutation(to_x);
  part.image_quant = mgr_->var_set(quant);
}

dd::Bdd SymbolicGame::successors(const dd::Bdd& from) const {
  dd::Bdd next = mgr_->bdd_false();
  if (form_ == RelationForm::full) {
    // (x, t, z): a robot step from an expandable state.
    const dd::Bdd step = from & robot_any_;
    // Successor game states, still with the old DFA state: pass (t) and human moves (y).
    next = mgr_->permute(mgr_->exists(step, x_set_), swap_xt_);
    next |= mgr_->permute(mgr_->and_exists(step, human_, xt_set_), swap_xy_);
    return next;
  }
  for (const FramedGroup& g : groups_) {
    const dd::Bdd step = from & g.robot;
    if (step.is_false()) continue;
    next |= mgr_->permute(mgr_->exists(step, g.x_bits), g.t_to_x);
    for (const HumanPart& h : g.human)
      next |= mgr_->permute(mgr_->and_exists(step, h.rel, h.image_quant), h.succ_to_x);
  }
  return next;
}

void SymbolicGame::build_reachable(const Deadline& deadline) {
  const dd::Bdd not_acc = !accepting_;
  reachable_ = initial_;
  dd::Bdd frontier = initial_;
  reach_layers_ = 0;
  while (!frontier.is_false()) {
    deadline.check("symbolic reachability");
    // The image of any set between the frontier and the reachable set gives the same new
    // states; the smaller diagram is the cheaper one to take the image of.
    dd::Bdd from = frontier & not_acc;
    const dd::Bdd all = reachable_ & not_acc;
    if (mgr_->node_count(all) < mgr_->node_count(from)) from = all;
    dd::Bdd next = successors(from);
    // DFA step on the successor's label, then zn -> z.
    next = mgr_->permute(mgr_->and_exists(next, dfa_rel_, z_set_), swap_zzn_);
    frontier = next & !reachable_;
    reachable_ |= frontier;
    if (!frontier.is_false()) ++reach_layers_;
  }
}

const dd::Bdd& SymbolicGame::game_reachable(const Deadline& deadline) {
  if (game_reachable_.valid()) return game_reachable_;
  // The game alone: every state expanded, no DFA.
  const dd::Bdd s0 = mgr_->exists(initial_, z_set_);
  dd::Bdd reach = s0, frontier = s0;
  while (!frontier.is_false()) {
    deadline.check("symbolic reachability");
    const dd::Bdd next = successors(frontier);
    frontier = next & !reach;
    reach |= frontier;
  }
  game_reachable_ = reach;
  return game_reachable_;
}

const dd::Bdd& SymbolicGame::reference_domain(const Deadline& deadline) {
  if (reference_domain_.valid()) return reference_domain_;
  dd::Bdd valid_z = mgr_->bdd_false();
  for (std::uint32_t q = 0; q < dfa_->num_states(); ++q) valid_z |= dfa_code(z_, q);
  reference_domain_ = game_reachable(deadline) & valid_z;
  return reference_domain_;
}

Assignment SymbolicGame::assignment(std::span<const std::uint32_t> state, std::uint32_t dfa_state,
                                    std::span<const std::uint32_t> t_state) const {
  if (state.size() != domain_.size() || (!t_state.empty() && t_state.size() != domain_.size()))
    throw Error(ErrorKind::usage, "symbolic game: state has the wrong number of variables");
  Assignment a(mgr_->num_vars());
  auto put = [&](const std::vector<dd::Var>& vars, std::span<const std::uint32_t> s) {
    for (std::size_t v = 0; v < s.size(); ++v) {
      if (s[v] >= domain_[v])
        throw Error(ErrorKind::usage, "symbolic game: value out of its domain");
      put_bits(vars, std::uint32_t(v), s[v], [&](dd::Var b, bool on) { a[b] = on; });
    }
  };
  put(x_, state);
  if (!t_state.empty()) put(t_, t_state);
  const std::uint32_t n = std::uint32_t(z_.size());
  if (dfa_state >= dfa_->num_states())
    throw Error(ErrorKind::usage, "symbolic game: DFA state out of range");
  for (std::uint32_t j = 0; j < n; ++j) a[z_[j]] = ((dfa_state >> (n - 1 - j)) & 1u) != 0;
  return a;
}

dd::Bdd SymbolicGame::state_cube(std::span<const std::uint32_t> state) const {
  if (state.size() != domain_.size())
    throw Error(ErrorKind::usage, "symbolic game: state has the wrong number of variables");
  // One cube over every x bit: strategy queries call this per state, and a conjunction of
  // per-variable cubes cost most of their time.
  std::vector<dd::Var> vs;
  std::vector<bool> vals;
  vs.reserve(x_.size());
  vals.reserve(x_.size());
  for (std::uint32_t v = 0; v < state.size(); ++v) {
    if (state[v] >= domain_[v]) return mgr_->bdd_false();
    put_bits(x_, v, state[v], [&](dd::Var b, bool on) {
      vs.push_back(b);
      vals.push_back(on);
    });
  }
  return mgr_->cube(vs, vals);
}

const std::vector<RobotRelation>& SymbolicGame::robot_relations() const {
  build_full_relations({});
  return relations_;
}

const dd::Bdd& SymbolicGame::robot_any() const {
  build_full_relations({});
  return robot_any_;
}

const dd::Bdd& SymbolicGame::human() const {
  build_full_relations({});
  return human_;
}

std::uint32_t SymbolicGame::group_of(std::uint32_t op) const {
  if (op >= op_group_.size() || op_group_[op] == ~0u)
    throw Error(ErrorKind::usage, "symbolic game: not a robot operator (or not framed)");
  return op_group_[op];
}

const dd::Bdd& SymbolicGame::operator_relation(std::uint32_t op) const {
  build_full_relations({});
  if (op >= op_rel_.size() || !op_rel_[op].valid())
    throw Error(ErrorKind::usage, "symbolic game: not a robot operator");
  return op_rel_[op];
}

namespace {

// Finds a path to true in f under a partial assignment `bits` (indexed by Var: 0 or 1 for a
// fixed bit, -1 for a bit the path may choose, low first) and leaves the chosen values in
// `bits`. No node is made, and a node found false under the fixed bits is not walked twice:
// strategy queries ask this for every state and operator.
bool witness(const dd::Bdd& f, std::vector<signed char>& bits,
             std::unordered_set<std::uint64_t>& dead) {
  if (f.is_true()) return true;
  if (f.is_false() || dead.count(f.id())) return false;
  signed char& b = bits.at(f.top_var());
  if (b >= 0) {
    if (witness(b ? f.high() : f.low(), bits, dead)) return true;
  } else {
    b = 0;
    if (witness(f.low(), bits, dead)) return true;
    b = 1;
    if (witness(f.high(), bits, dead)) return true;
    b = -1;
  }
  dead.insert(f.id());
  return false;
}

}  // namespace

std::optional<std::vector<std::uint32_t>> SymbolicGame::robot_successor(
    std::span<const std::uint32_t> state, std::uint32_t op) const {
  if (state.size() != domain_.size())
    throw Error(ErrorKind::usage, "symbolic game: state has the wrong number of variables");
  // Full: R_a(x, t) over every t bit. Framed: R(x, t_W) of op alone (its precondition and
  // effects), built once per operator; the other variables keep their values.
  const dd::Bdd* r = nullptr;
  std::vector<std::uint32_t> written;
  if (form_ == RelationForm::full) {
    r = &operator_relation(op);
    written.resize(domain_.size());
    for (std::uint32_t v = 0; v < domain_.size(); ++v) written[v] = v;
  } else {
    const FramedGroup& g = groups_.at(group_of(op));
    if (successor_rel_.size() < arena_->task.operators.size())
      successor_rel_.resize(arena_->task.operators.size());
    dd::Bdd& rel = successor_rel_[op];
    if (!rel.valid()) {
      const pddl::Operator& o = arena_->task.operators.at(op);
      const View vx = uniform(Copy::x);
      rel = conjunction(vx, o.precondition);
      for (std::uint32_t v : g.writes) rel &= effect_on(vx, Copy::t, o, v, false);
    }
    r = &rel;
    written = g.writes;
  }
  std::vector<signed char> bits(mgr_->num_vars(), -1);
  for (std::uint32_t v = 0; v < state.size(); ++v) {
    if (state[v] >= domain_[v]) return std::nullopt;
    put_bits(x_, v, state[v], [&](dd::Var b, bool on) { bits[b] = on ? 1 : 0; });
  }
  std::unordered_set<std::uint64_t> dead;
  if (!witness(*r, bits, dead)) return std::nullopt;
  std::vector<std::uint32_t> t(state.begin(), state.end());
  for (std::uint32_t v : written) {
    std::uint32_t val = 0;
    for (std::uint32_t i = 0; i < num_bits_[v]; ++i)
      val = (val << 1) | (bits[t_[first_bit_[v] + i]] == 1 ? 1u : 0u);
    t[v] = val;
  }
  return t;
}

double SymbolicGame::count_product_states(const dd::Bdd& set) const {
  // The sets depend only on x and z bits.
  return mgr_->sat_count(set, x_.size() + z_.size());
}

double SymbolicGame::count_game_states(const dd::Bdd& set) const {
  return mgr_->sat_count(mgr_->exists(set, z_set_), x_.size());
}

std::size_t SymbolicGame::relation_nodes() const {
  std::vector<dd::Bdd> roots;
  if (form_ == RelationForm::framed) {
    for (const auto& r : framed_) roots.push_back(r.rel);
    for (const auto& g : groups_)
      for (const auto& h : g.human) roots.push_back(h.rel);
    return mgr_->node_count(roots);
  }
  for (const auto& r : relations_) roots.push_back(r.rel);
  roots.push_back(human_);
  return mgr_->node_count(roots);
}

}  // namespace quasar::game
