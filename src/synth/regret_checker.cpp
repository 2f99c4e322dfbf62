// Independent regret checker and brute-force evaluator: see regret_checker.hpp. Nothing
// here calls the regret engines' code; the product, cooperative values and ba are
// recomputed from the game graph and the DFA view.
#include "synth/regret_checker.hpp"

#include <algorithm>
#include <deque>
#include <unordered_map>
#include <vector>

#include "common/error.hpp"

namespace quasar::synth {
namespace {

using dd::kInf;
using dd::Value;

/// The checker's own product of the reachable game and the DFA (forward BFS).
struct CheckerProduct {
  const game::ExplicitGame& game;
  std::vector<std::uint32_t> s, z;
  std::vector<std::uint8_t> accepting;
  std::vector<std::uint32_t> succ_begin;  // per node: offset of its first response's successor
  std::vector<std::uint32_t> succ;
  std::vector<Value> coop;  // cooperative cost-to-go (kInf: the task cannot be finished)

  CheckerProduct(const CheckGame& g, const Deadline& deadline) : game(g.game) {
    const game::GameGraph& gg = game.graph;
    const game::DfaView& dfa = g.dfa;
    std::unordered_map<std::uint64_t, std::uint32_t> id;
    auto node = [&](std::uint32_t gs, std::uint32_t q) {
      auto [it, fresh] = id.try_emplace((std::uint64_t(gs) << 32) | q, std::uint32_t(s.size()));
      if (fresh) {
        s.push_back(gs);
        z.push_back(q);
        accepting.push_back(dfa.accepting.at(q));
      }
      return it->second;
    };
    const game::DfaStepper stepper(dfa, "regret check");
    node(gg.initial, dfa.initial);
    for (std::uint32_t i = 0; i < s.size(); ++i) {
      if ((i & 0xfff) == 0) deadline.check("regret check (product)");
      succ_begin.push_back(std::uint32_t(succ.size()));
      if (accepting[i]) continue;
      const std::uint32_t gs = s[i];
      for (std::uint32_t c = gg.choice_begin[gs]; c < gg.choice_begin[gs + 1]; ++c)
        for (std::uint32_t r = gg.resp_begin[c]; r < gg.resp_begin[c + 1]; ++r) {
          const std::uint32_t t = gg.resp_target[r];
          const std::uint32_t q2 = stepper.step(z[i], game.values(t));
          const std::uint32_t j = node(t, q2);  // may reallocate s, z
          succ.push_back(j);
        }
    }
    succ_begin.push_back(std::uint32_t(succ.size()));
    // Cooperative cost-to-go by Gauss–Seidel sweeps (the engines use Dijkstra / VI).
    coop.assign(s.size(), kInf);
    for (std::uint32_t i = 0; i < s.size(); ++i)
      if (accepting[i]) coop[i] = 0;
    for (bool changed = true; changed;) {
      deadline.check("regret check (cooperative values)");
      changed = false;
      for (std::uint32_t i = std::uint32_t(s.size()); i-- > 0;) {
        if (accepting[i]) continue;
        Value best = coop[i];
        for_each_choice(i, [&](std::uint32_t c, std::uint32_t first, std::uint32_t last) {
          Value m = kInf;
          for (std::uint32_t k = first; k < last; ++k) m = std::min(m, coop[succ[k]]);
          if (m != kInf) best = std::min(best, m + game.graph.choice_cost[c]);
        });
        if (best < coop[i]) {
          coop[i] = best;
          changed = true;
        }
      }
    }
  }

  /// f(game choice, first successor slot, end slot) for every robot choice of node i.
  template <class F>
  void for_each_choice(std::uint32_t i, F&& f) const {
    const game::GameGraph& gg = game.graph;
    const std::uint32_t gs = s[i];
    std::uint32_t k = succ_begin[i];
    for (std::uint32_t c = gg.choice_begin[gs]; c < gg.choice_begin[gs + 1]; ++c) {
      const std::uint32_t n = gg.resp_begin[c + 1] - gg.resp_begin[c];
      f(c, k, k + n);
      k += n;
    }
  }

  /// c(a) + min_h coop(succ) for choice c of node i (slots [first, last)).
  Value coop_after(std::uint32_t c, std::uint32_t first, std::uint32_t last) const {
    Value m = kInf;
    for (std::uint32_t k = first; k < last; ++k) m = std::min(m, coop[succ[k]]);
    return m == kInf ? kInf : m + game.graph.choice_cost[c];
  }

  /// ba of §6.3 at node i with utility u for the choice c (cVal of the others, ∞ beyond B).
  Value best_alternative(std::uint32_t i, Value u, std::uint32_t chosen, Value budget) const {
    const game::GameGraph& gg = game.graph;
    if (gg.choice_begin[s[i] + 1] - gg.choice_begin[s[i]] < 2) return kInf;
    Value best = kInf;
    for_each_choice(i, [&](std::uint32_t c, std::uint32_t first, std::uint32_t last) {
      if (c == chosen) return;
      const Value x = coop_after(c, first, last);
      if (x != kInf && u + x <= budget) best = std::min(best, u + x);
    });
    return best;
  }

  std::span<const std::uint32_t> values(std::uint32_t i) const { return game.values(s[i]); }
};

struct Key {
  std::uint32_t node;
  Value u, b;
  bool operator==(const Key& o) const { return node == o.node && u == o.u && b == o.b; }
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = k.node * 0x9e3779b97f4a7c15ULL;
    h ^= std::uint64_t(k.u) + 0x7f4a7c159e3779b9ULL + (h << 6) + (h >> 2);
    h ^= std::uint64_t(k.b) + 0x94d049bb133111ebULL + (h << 6) + (h >> 2);
    return std::size_t(h * 0xbf58476d1ce4e5b9ULL);
  }
};

class Replay {
 public:
  Replay(const CheckerProduct& p, Value budget, const RegretSolution& st,
         const RegretCheckOptions& o)
      : p_(p), budget_(budget), st_(st), opt_(o) {}

  /// Worst regret from (node, u, b); sets error_ on a violation.
  Value worst(std::uint32_t i, Value u, Value b) {
    if (!error_.empty()) return kInf;
    worst_u_ = std::max(worst_u_, u);
    if (p_.accepting[i]) return u - std::min(u, b);
    const Key key{i, u, b};
    auto it = memo_.find(key);
    if (it != memo_.end()) {
      if (it->second == kOnStack) error_ = "the strategy can cycle (the task is never finished)";
      return it->second;
    }
    memo_[key] = kOnStack;
    if ((memo_.size() & 0xfff) == 0) opt_.deadline.check("regret check");
    std::vector<std::uint32_t> ops = st_.optimal_ops(p_.values(i), p_.z[i], u, b);
    if (ops.empty()) {
      error_ =
          "the strategy names no action at a non-accepting state (u = " + std::to_string(u) + ")";
      return kInf;
    }
    if (!opt_.all_optimal) ops.resize(1);
    Value res = 0;
    for (std::uint32_t op : ops) {
      bool found = false;
      p_.for_each_choice(i, [&](std::uint32_t c, std::uint32_t first, std::uint32_t last) {
        if (found || p_.game.graph.choice_op[c] != op || !error_.empty()) return;
        found = true;
        const Value u2 = u + p_.game.graph.choice_cost[c];
        if (u2 > budget_) {
          error_ = "the strategy exceeds the budget " + std::to_string(budget_) + " (utility " +
                   std::to_string(u2) + ")";
          return;
        }
        const Value b2 = std::min(b, p_.best_alternative(i, u, c, budget_));
        for (std::uint32_t k = first; k < last && error_.empty(); ++k)
          res = std::max(res, worst(p_.succ[k], u2, b2));
      });
      if (!found && error_.empty())
        error_ = "the strategy names operator " + std::to_string(op) + ", not enabled there";
    }
    memo_[key] = res;
    return res;
  }

  std::string error_;
  Value worst_u_ = 0;
  std::uint64_t states() const { return memo_.size(); }

 private:
  static constexpr Value kOnStack = -1;
  const CheckerProduct& p_;
  Value budget_;
  const RegretSolution& st_;
  const RegretCheckOptions& opt_;
  std::unordered_map<Key, Value, KeyHash> memo_;
};

}  // namespace

RegretCheckResult check_regret_strategy(const CheckGame& g, Value budget, Value claimed,
                                        const RegretSolution& st, const RegretCheckOptions& opt) {
  RegretCheckResult res;
  res.claimed = claimed;
  auto fail = [&](const std::string& m) {
    res.ok = false;
    res.message = m;
    return res;
  };
  if (claimed == kInf || budget == kInf || budget < 0)
    return fail("no regret strategy to check (no finite budget)");
  for (std::int64_t c : g.game.graph.choice_cost)
    if (c < 1) return fail("regret check needs every robot action to cost at least 1");
  const CheckerProduct p(g, opt.deadline);
  Replay rp(p, budget, st, opt);
  res.achieved = rp.worst(0, 0, kInf);
  res.outcome_states = rp.states();
  res.worst_utility = rp.worst_u_;
  if (!rp.error_.empty()) return fail(rp.error_);
  if (res.achieved != claimed)
    return fail("the strategy's worst-case regret is " + std::to_string(res.achieved) +
                ", the engine claims " + std::to_string(claimed));
  if (opt.certify_optimal) {
    // Walk all of G^br with the checker's own ba; V must be a lower bound of W*.
    std::unordered_map<Key, Value, KeyHash> v;
    std::deque<Key> queue;
    auto visit = [&](const Key& k) -> Value {
      auto it = v.find(k);
      if (it != v.end()) return it->second;
      const Value x = p.accepting[k.node] ? k.u - std::min(k.u, k.b)
                                          : st.value(p.values(k.node), p.z[k.node], k.u, k.b);
      v.emplace(k, x);
      if (!p.accepting[k.node]) queue.push_back(k);
      return x;
    };
    bool complete = true;
    std::string violation;
    if (visit({0, 0, kInf}) != claimed) violation = "value() of the initial state is not the claim";
    while (!queue.empty() && violation.empty()) {
      if (v.size() > opt.max_certify_states) {
        complete = false;
        break;
      }
      if ((v.size() & 0xfff) == 0) opt.deadline.check("regret check (certification)");
      const Key k = queue.front();
      queue.pop_front();
      const Value vx = v.at(k);
      p.for_each_choice(k.node, [&](std::uint32_t c, std::uint32_t first, std::uint32_t last) {
        const Value u2 = k.u + p.game.graph.choice_cost[c];
        if (u2 > budget || !violation.empty()) return;  // over budget: losing, no constraint
        const Value b2 = std::min(k.b, p.best_alternative(k.node, k.u, c, budget));
        Value m = 0;
        for (std::uint32_t s = first; s < last; ++s) m = std::max(m, visit({p.succ[s], u2, b2}));
        if (vx != kInf && m < vx)
          violation = "value() is not a lower bound at a state with u = " + std::to_string(k.u);
      });
    }
    res.certified_states = v.size();
    if (!violation.empty()) return fail("optimality certificate: " + violation);
    res.optimality_certified = complete;
  }
  res.ok = true;
  res.message =
      "regret " + std::to_string(res.achieved) +
      " on every human behaviour, total cost <= " + std::to_string(res.worst_utility) +
      " <= B = " + std::to_string(budget) + " (" + std::to_string(res.outcome_states) +
      " strategy states" +
      (opt.certify_optimal
           ? (res.optimality_certified ? ", optimal: certified on " +
                                             std::to_string(res.certified_states) + " G^br states"
                                       : ", optimality not certified (G^br too large)")
           : "") +
      ")";
  return res;
}

namespace {

class BruteForce {
 public:
  BruteForce(const CheckGame& g, Value budget, std::uint64_t max_nodes)
      : g_(g), stepper_(g.dfa, "brute force"), budget_(budget), max_nodes_(max_nodes) {}

  /// Min over strategies, max over plays, of the play's regret from (s, z) with utility u
  /// and best alternative b so far. kInf = cannot always finish within the budget.
  Value regret(std::uint32_t s, std::uint32_t z, Value u, Value b) {
    if (g_.dfa.accepting[z]) return u - std::min(u, b);
    tick();
    const game::GameGraph& gg = g_.game.graph;
    Value best = kInf;
    for (std::uint32_t c = gg.choice_begin[s]; c < gg.choice_begin[s + 1]; ++c) {
      const Value u2 = u + gg.choice_cost[c];
      if (u2 > budget_) continue;
      // ba: the best total cost of another robot action at this point, the human helping.
      Value best_alternative = kInf;
      if (gg.choice_begin[s + 1] - gg.choice_begin[s] > 1)
        for (std::uint32_t c2 = gg.choice_begin[s]; c2 < gg.choice_begin[s + 1]; ++c2)
          if (c2 != c) best_alternative = std::min(best_alternative, coop_total(z, u, c2));
      const Value b2 = std::min(b, best_alternative);
      Value worst = 0;
      for (std::uint32_t r = gg.resp_begin[c]; r < gg.resp_begin[c + 1] && worst != kInf; ++r) {
        const std::uint32_t t = gg.resp_target[r];
        worst = std::max(worst, regret(t, step(z, t), u2, b2));
      }
      best = std::min(best, worst);
    }
    return best;
  }

 private:
  /// Cheapest total cost (≤ B) of a play from (DFA state z, utility u) starting with choice c.
  Value coop_total(std::uint32_t z, Value u, std::uint32_t c) {
    tick();
    const game::GameGraph& gg = g_.game.graph;
    const Value u2 = u + gg.choice_cost[c];
    if (u2 > budget_) return kInf;
    Value best = kInf;
    for (std::uint32_t r = gg.resp_begin[c]; r < gg.resp_begin[c + 1]; ++r) {
      const std::uint32_t t = gg.resp_target[r];
      const std::uint32_t z2 = step(z, t);
      if (g_.dfa.accepting[z2]) return u2;  // cannot do better than finishing now
      for (std::uint32_t c2 = gg.choice_begin[t]; c2 < gg.choice_begin[t + 1]; ++c2)
        best = std::min(best, coop_total(z2, u2, c2));
    }
    return best;
  }

  std::uint32_t step(std::uint32_t z, std::uint32_t t) const {
    return stepper_.step(z, g_.game.values(t));
  }

  void tick() {
    if (++nodes_ > max_nodes_) throw Error(ErrorKind::memory_limit, "brute force: too many plays");
  }

  const CheckGame& g_;
  game::DfaStepper stepper_;
  Value budget_;
  std::uint64_t max_nodes_, nodes_ = 0;
};

}  // namespace

std::optional<Value> brute_force_regret(const CheckGame& g, Value budget, std::uint64_t max_nodes) {
  for (std::int64_t c : g.game.graph.choice_cost)
    if (c < 1) throw Error(ErrorKind::usage, "brute force: every robot action must cost >= 1");
  BruteForce bf(g, budget, max_nodes);
  try {
    return bf.regret(g.game.graph.initial, g.dfa.initial, 0, kInf);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::memory_limit) return std::nullopt;
    throw;
  }
}

}  // namespace quasar::synth
