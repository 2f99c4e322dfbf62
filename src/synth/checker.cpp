// Independent strategy checker (see checker.hpp). Deliberately shares no code with the
// solvers: its own product exploration, cycle detection, longest/shortest paths, attractor.
#include "synth/checker.hpp"

#include <algorithm>
#include <memory>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "common/checked.hpp"
#include "common/error.hpp"

namespace quasar::synth {
namespace {

using dd::kInf;
using dd::Value;

// The checker shares no value code with the engines: only common/checked.hpp's arithmetic.
Value sat_add(Value a, Value b) {
  return add_exact(a, b, ErrorKind::input, "checker: a play's cost overflows 64-bit integers");
}

/// On-the-fly product over the game graph: node = (game state, DFA state).
class Explorer {
 public:
  explicit Explorer(const CheckGame& g) : g_(g), stepper_(checked_view(g), "checker") {}

  std::span<const std::uint32_t> values(std::uint32_t s) const { return g_.game.values(s); }

  /// DFA state after moving to game state s from DFA state z (reads s's label).
  std::uint32_t step(std::uint32_t z, std::uint32_t s) { return stepper_.step(z, values(s)); }

  std::uint32_t node(std::uint32_t s, std::uint32_t z) {
    const std::uint64_t k = (std::uint64_t(s) << 32) | z;
    auto [it, fresh] = ids_.try_emplace(k, std::uint32_t(state_.size()));
    if (fresh) {
      state_.push_back(s);
      dfa_.push_back(z);
    }
    return it->second;
  }
  std::uint32_t size() const { return std::uint32_t(state_.size()); }
  std::uint32_t state(std::uint32_t n) const { return state_[n]; }
  std::uint32_t dfa(std::uint32_t n) const { return dfa_[n]; }
  bool accepting(std::uint32_t n) const { return g_.dfa.accepting[dfa_[n]] != 0; }
  const game::GameGraph& graph() const { return g_.game.graph; }

  /// The choice at game state s that plays operator op, or -1.
  std::int64_t choice_of(std::uint32_t s, std::uint32_t op) const {
    const auto& gr = g_.game.graph;
    for (std::uint32_t c = gr.choice_begin[s]; c < gr.choice_begin[s + 1]; ++c)
      if (gr.choice_op[c] == op) return c;
    return -1;
  }

  std::string describe(std::uint32_t n) const {
    std::ostringstream os;
    os << "game state " << state_[n] << " [";
    const auto vals = values(state_[n]);
    for (std::size_t i = 0; i < vals.size(); ++i) os << (i ? " " : "") << vals[i];
    os << "], DFA state " << dfa_[n];
    return os.str();
  }

 private:
  /// The DFA view, once its propositions are known to read existing variables.
  static const game::DfaView& checked_view(const CheckGame& g) {
    if (!g.dfa.step || g.dfa.accepting.size() != g.dfa.num_states)
      throw Error(ErrorKind::usage, "checker: incomplete DFA view");
    for (const auto& p : g.dfa.props)
      if (p.var >= g.game.num_vars)
        throw Error(ErrorKind::usage, "checker: proposition variable out of range");
    return g.dfa;
  }

  const CheckGame& g_;
  game::DfaStepper stepper_;
  std::unordered_map<std::uint64_t, std::uint32_t> ids_;
  std::vector<std::uint32_t> state_, dfa_;
};

struct Edge {
  std::uint32_t from;
  std::uint32_t choice;
};

/// Whole reachable product (every robot choice, every response).
struct FullProduct {
  std::vector<std::uint32_t> choice_begin;  // per node, into choices
  std::vector<std::uint32_t> choice_id;     // game-graph choice index
  std::vector<std::uint32_t> succ_begin;    // per choice, into succ
  std::vector<std::uint32_t> succ;
};

FullProduct explore_all(Explorer& ex, std::uint32_t root, const Deadline& dl) {
  FullProduct fp;
  const auto& gr = ex.graph();
  fp.choice_begin.push_back(0);
  fp.succ_begin.push_back(0);
  for (std::uint32_t n = root; n < ex.size(); ++n) {  // nodes are numbered in BFS order
    if ((n & 0xff) == 0) dl.check("strategy check");
    if (!ex.accepting(n)) {
      const std::uint32_t s = ex.state(n), z = ex.dfa(n);
      for (std::uint32_t c = gr.choice_begin[s]; c < gr.choice_begin[s + 1]; ++c) {
        fp.choice_id.push_back(c);
        for (std::uint32_t r = gr.resp_begin[c]; r < gr.resp_begin[c + 1]; ++r) {
          const std::uint32_t t = gr.resp_target[r];
          fp.succ.push_back(ex.node(t, ex.step(z, t)));
        }
        fp.succ_begin.push_back(std::uint32_t(fp.succ.size()));
      }
    }
    fp.choice_begin.push_back(std::uint32_t(fp.choice_id.size()));
  }
  return fp;
}

/// Independent attractor: can the robot force an accepting node from `root`?
bool robot_can_force(const Explorer& ex, const FullProduct& fp, std::uint32_t root) {
  const std::uint32_t n = ex.size(), nc = std::uint32_t(fp.choice_id.size());
  std::vector<std::uint32_t> owner(nc);
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t c = fp.choice_begin[v]; c < fp.choice_begin[v + 1]; ++c) owner[c] = v;
  std::vector<std::vector<std::uint32_t>> users(n);  // node -> choices having it as successor
  std::vector<std::uint32_t> count(nc);
  for (std::uint32_t c = 0; c < nc; ++c) {
    count[c] = fp.succ_begin[c + 1] - fp.succ_begin[c];
    for (std::uint32_t i = fp.succ_begin[c]; i < fp.succ_begin[c + 1]; ++i)
      users[fp.succ[i]].push_back(c);
  }
  std::vector<std::uint8_t> win(n, 0);
  std::vector<std::uint32_t> work;
  for (std::uint32_t v = 0; v < n; ++v)
    if (ex.accepting(v)) {
      win[v] = 1;
      work.push_back(v);
    }
  while (!work.empty()) {
    const std::uint32_t v = work.back();
    work.pop_back();
    for (std::uint32_t c : users[v])
      if (--count[c] == 0 && !win[owner[c]]) {
        win[owner[c]] = 1;
        work.push_back(owner[c]);
      }
  }
  return win[root] != 0;
}

/// Phase 1 of a claimed ∞ (no winning strategy; coop: no reaching play): there is nothing
/// to replay, so prove it on the whole reachable product.
CheckResult confirm_no_strategy(Explorer& ex, std::uint32_t root, Objective objective,
                                CheckResult res, const Deadline& dl) {
  FullProduct fp = explore_all(ex, root, dl);
  res.product_states = ex.size();
  bool reachable = false;
  if (objective == Objective::coop) {
    for (std::uint32_t v = 0; v < ex.size() && !reachable; ++v) reachable = ex.accepting(v);
  } else {
    reachable = robot_can_force(ex, fp, root);
  }
  res.ok = !reachable;
  res.message = res.ok ? "confirmed: no winning strategy"
                       : (objective == Objective::coop
                              ? "claimed infinite cooperative value, but an accepting state is "
                                "reachable"
                              : "claimed no winning strategy, but the robot can force the task");
  return res;
}

/// The outcome graph of a strategy: per product node the robot's allowed choices and their
/// successors (nodes numbered by the Explorer, in BFS order from the root).
struct OutcomeGraph {
  struct Node {
    std::vector<std::uint32_t> choices;             // game-graph choices
    std::vector<std::vector<std::uint32_t>> succs;  // per choice
  };
  std::vector<Node> nodes;
  std::string failure;  ///< non-empty: the strategy is not playable (dead end, bad operator)
};

/// Phase 2: replays the strategy against every response, expanding nodes in creation order.
OutcomeGraph build_outcome(Explorer& ex, std::uint32_t root, Objective objective,
                           const StrategyFn& strategy, const CheckOptions& opt) {
  OutcomeGraph out;
  const auto& gr = ex.graph();
  for (std::uint32_t n = root; n < ex.size(); ++n) {
    if ((n & 0xff) == 0) opt.deadline.check("strategy check");
    out.nodes.emplace_back();
    if (ex.accepting(n)) continue;
    const std::uint32_t s = ex.state(n), z = ex.dfa(n);
    std::vector<std::uint32_t> ops = strategy(ex.values(s), z);
    if (ops.empty()) {
      if (objective == Objective::coop) continue;  // a dead end is allowed off the cheap play
      out.failure = "dead end: the strategy has no action at " + ex.describe(n);
      return out;
    }
    if (!opt.all_optimal || objective == Objective::coop) ops.resize(1);
    for (std::uint32_t op : ops) {
      const std::int64_t c = ex.choice_of(s, op);
      if (c < 0) {
        out.failure = "the strategy plays operator " + std::to_string(op) +
                      ", which is not enabled at " + ex.describe(n);
        return out;
      }
      if (gr.resp_begin[c] == gr.resp_begin[c + 1]) {
        out.failure = "operator " + std::to_string(op) + " has no successor at " + ex.describe(n);
        return out;
      }
      std::vector<std::uint32_t> succ;
      for (std::uint32_t r = gr.resp_begin[c]; r < gr.resp_begin[c + 1]; ++r) {
        const std::uint32_t t = gr.resp_target[r];
        succ.push_back(ex.node(t, ex.step(z, t)));
      }
      out.nodes[n].choices.push_back(std::uint32_t(c));
      out.nodes[n].succs.push_back(std::move(succ));
    }
  }
  return out;
}

/// Phase 3, cooperative: the cheapest play of the outcome from every node (shortest path to
/// an accepting node, reverse Dijkstra).
std::vector<Value> cheapest_play_costs(const Explorer& ex, const OutcomeGraph& out) {
  const auto& gr = ex.graph();
  const std::uint32_t n_out = std::uint32_t(out.nodes.size());
  std::vector<Value> cost(n_out, kInf);
  std::vector<std::vector<std::pair<std::uint32_t, Value>>> parents(n_out);
  for (std::uint32_t v = 0; v < n_out; ++v)
    for (std::size_t i = 0; i < out.nodes[v].choices.size(); ++i)
      for (std::uint32_t t : out.nodes[v].succs[i])
        parents[t].emplace_back(v, gr.choice_cost[out.nodes[v].choices[i]]);
  using Item = std::pair<Value, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (std::uint32_t v = 0; v < n_out; ++v)
    if (ex.accepting(v)) {
      cost[v] = 0;
      pq.emplace(0, v);
    }
  while (!pq.empty()) {
    auto [d, v] = pq.top();
    pq.pop();
    if (d != cost[v]) continue;
    for (auto [u, c] : parents[v])
      if (const Value cd = sat_add(c, d); cd < cost[u]) {
        cost[u] = cd;
        pq.emplace(cost[u], u);
      }
  }
  return cost;
}

/// Phase 3, min-max / qualitative: the worst case from every node (longest path in the
/// outcome, which must be acyclic; iterative DFS). Sets `failure` on a cycle.
std::vector<Value> worst_case_costs(const Explorer& ex, const OutcomeGraph& out, std::uint32_t root,
                                    std::string& failure) {
  const auto& gr = ex.graph();
  const std::uint32_t n_out = std::uint32_t(out.nodes.size());
  std::vector<Value> cost(n_out, kInf);
  std::vector<std::uint8_t> color(n_out, 0);  // 0 new, 1 on stack, 2 done
  struct Frame {
    std::uint32_t v;
    std::size_t ci = 0, si = 0;
  };
  std::vector<Frame> stack{{root}};
  color[root] = 1;
  while (!stack.empty()) {
    Frame& f = stack.back();
    const OutcomeGraph::Node& o = out.nodes[f.v];
    if (f.ci < o.choices.size()) {
      if (f.si < o.succs[f.ci].size()) {
        const std::uint32_t t = o.succs[f.ci][f.si++];
        if (color[t] == 1) {
          failure = "the outcome has a cycle through " + ex.describe(t);
          return cost;
        }
        if (color[t] == 0) {
          color[t] = 1;
          stack.push_back({t});
        }
        continue;
      }
      f.si = 0;
      ++f.ci;
      continue;
    }
    Value w = 0;  // accepting nodes have no choices: 0
    for (std::size_t i = 0; i < o.choices.size(); ++i) {
      Value m = 0;
      for (std::uint32_t t : o.succs[i]) m = std::max(m, cost[t]);
      w = std::max(w, sat_add(gr.choice_cost[o.choices[i]], m));
    }
    cost[f.v] = w;
    color[f.v] = 2;
    stack.pop_back();
  }
  return cost;
}

/// Phase 4 (min-max / coop with values): the claimed values satisfy the Bellman inequality
/// on the whole reachable product. Returns a failure message, or "" (then `certified` says
/// whether every cost is >= 1, which makes the values a lower bound).
std::string certify_values(Explorer& ex, std::uint32_t root, Objective objective, dd::Value claimed,
                           const ValueFn& values, const Deadline& dl, CheckResult& res) {
  const auto& gr = ex.graph();
  FullProduct fp = explore_all(ex, root, dl);
  res.product_states = ex.size();
  std::vector<Value> v(ex.size());
  for (std::uint32_t u = 0; u < ex.size(); ++u) v[u] = values(ex.values(ex.state(u)), ex.dfa(u));
  if (v[root] != claimed)
    return "the solution's value at the initial state (" + value_text(v[root]) +
           ") differs from the claimed value";
  bool min_cost_ok = true;
  for (std::uint32_t u = 0; u < ex.size(); ++u) {
    if ((u & 0xff) == 0) dl.check("optimality certificate");
    if (ex.accepting(u)) {
      if (v[u] != 0) return "nonzero value at accepting " + ex.describe(u);
      continue;
    }
    if (v[u] < 0) return "negative value at " + ex.describe(u);
    for (std::uint32_t c = fp.choice_begin[u]; c < fp.choice_begin[u + 1]; ++c) {
      const std::int64_t cc = gr.choice_cost[fp.choice_id[c]];
      if (cc < 1) min_cost_ok = false;
      Value m = objective == Objective::coop ? kInf : 0;
      for (std::uint32_t i = fp.succ_begin[c]; i < fp.succ_begin[c + 1]; ++i)
        m = objective == Objective::coop ? std::min(m, v[fp.succ[i]]) : std::max(m, v[fp.succ[i]]);
      const std::string op = std::to_string(gr.choice_op[fp.choice_id[c]]);
      if (v[u] != kInf && sat_add(cc, m) < v[u])
        return "value " + value_text(v[u]) + " at " + ex.describe(u) +
               " is not optimal: operator " + op + " achieves " + value_text(sat_add(cc, m));
      if (v[u] == kInf && sat_add(cc, m) != kInf)
        return "infinite value at " + ex.describe(u) + " but operator " + op + " achieves " +
               value_text(sat_add(cc, m));
    }
  }
  res.optimality_certified = min_cost_ok;
  return "";
}

}  // namespace

CheckResult check_strategy(const CheckGame& g, Objective objective, dd::Value claimed,
                           const StrategyFn& strategy, const ValueFn& values,
                           const CheckOptions& opt) {
  CheckResult res;
  res.claimed = claimed;
  const auto& gr = g.game.graph;
  if (gr.num_states() == 0) {
    res.message = "empty game";
    return res;
  }
  Explorer ex(g);
  const std::uint32_t root = ex.node(gr.initial, g.dfa.initial);
  if (claimed == kInf) return confirm_no_strategy(ex, root, objective, res, opt.deadline);

  auto fail = [&](std::string msg) {
    res.ok = false;
    res.message = std::move(msg);
    return res;
  };
  const OutcomeGraph out = build_outcome(ex, root, objective, strategy, opt);
  res.outcome_states = ex.size();
  if (!out.failure.empty()) return fail(out.failure);

  std::string failure;
  const std::vector<Value> cost = objective == Objective::coop
                                      ? cheapest_play_costs(ex, out)
                                      : worst_case_costs(ex, out, root, failure);
  if (!failure.empty()) return fail(failure);
  res.achieved = cost[root];
  if (objective == Objective::coop && res.achieved == kInf)
    return fail("the strategy's outcome never reaches the task");
  if (objective != Objective::qual && res.achieved != claimed)
    return fail("the strategy's " + std::string(objective == Objective::coop ? "best" : "worst") +
                "-case cost is " + value_text(res.achieved) + ", but the claimed value is " +
                value_text(claimed));
  res.ok = true;
  res.message = "strategy verified over " + std::to_string(out.nodes.size()) + " outcome states";

  if (opt.certify_optimal && objective != Objective::qual && values) {
    failure = certify_values(ex, root, objective, claimed, values, opt.deadline, res);
    if (!failure.empty()) return fail(failure);
    if (res.optimality_certified) res.message += "; optimal value certified";
  }
  return res;
}

CheckResult check_solution(const CheckGame& g, const Solution& solution,
                           const CheckOptions& options) {
  StrategyFn strat = [&](std::span<const std::uint32_t> s, std::uint32_t z) {
    return solution.optimal_ops(s, z);
  };
  ValueFn vals = [&](std::span<const std::uint32_t> s, std::uint32_t z) {
    return solution.value(s, z);
  };
  return check_strategy(g, solution.objective(), solution.initial_value(), strat, vals, options);
}

}  // namespace quasar::synth
