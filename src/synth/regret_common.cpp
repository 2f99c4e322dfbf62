// Budget arithmetic of the regret contract (regret.hpp) and the explicit regret engines'
// shared graph builders (regret_internal.hpp).
#include <algorithm>
#include <cctype>
#include <numeric>
#include <set>

#include "common/error.hpp"
#include "synth/regret_internal.hpp"

namespace quasar::synth {

RegFactor parse_reg_factor(const std::string& text, const std::string& option) {
  auto bad = [&](const std::string& why) {
    return Error(ErrorKind::usage, option + " '" + text + "': " + why);
  };
  std::size_t i = 0;
  std::int64_t num = 0, den = 1;
  bool digits = false, dot = false;
  if (i < text.size() && text[i] == '+') ++i;
  for (; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '.' && !dot) {
      dot = true;
      continue;
    }
    if (!std::isdigit(static_cast<unsigned char>(ch)))
      throw bad(text.find('-') != std::string::npos ? "must be >= 1"
                                                    : "not a plain decimal number (e.g. 1.25)");
    if (num > (INT64_C(1) << 52) || (dot && den > INT64_C(1000000000000)))
      throw bad("too many digits");
    num = num * 10 + (ch - '0');
    if (dot) den *= 10;
    digits = true;
  }
  if (!digits) throw bad("not a plain decimal number (e.g. 1.25)");
  if (num < den) throw bad("must be >= 1 (B = ceil(F x min budget) must not fall below it)");
  const std::int64_t g = std::gcd(num, den);
  return RegFactor{num / g, den / g};
}

std::int64_t resolve_budget(dd::Value min_budget, const BudgetChoice& choice) {
  if (min_budget == dd::kInf || min_budget < 0)
    throw Error(ErrorKind::internal, "resolve_budget: no finite min budget");
  if (choice.budget) {
    const std::int64_t b = *choice.budget;
    const std::string& name = choice.budget_name;
    if (b < 0) throw Error(ErrorKind::usage, name + " " + std::to_string(b) + " is negative");
    if (b < min_budget)
      throw Error(ErrorKind::usage, name + " " + std::to_string(b) + " is below the min budget " +
                                        std::to_string(min_budget) +
                                        " (no strategy can always finish the task within it)");
    return b;
  }
  const RegFactor f = choice.factor;
  if (f.den <= 0 || f.num < f.den) throw Error(ErrorKind::usage, "--reg-factor must be >= 1");
  // ceil(num * v / den) with checked multiplication.
  std::int64_t prod = 0;
  if (__builtin_mul_overflow(f.num, min_budget, &prod))
    throw Error(ErrorKind::usage, "--reg-factor: budget overflows 64-bit integers");
  return prod / f.den + (prod % f.den != 0 ? 1 : 0);
}

void check_unrolled_budget(std::int64_t budget, const BudgetChoice& choice,
                           const std::string& engine, const std::string& instead) {
  if (budget <= kMaxUnrolledBudget) return;
  const std::string how = choice.budget
                              ? choice.budget_name + " " + std::to_string(budget)
                              : "B = ceil(--reg-factor x min budget) = " + std::to_string(budget);
  throw Error(ErrorKind::usage,
              how + ": " + engine + " unrolls the game by utility, one layer per unit of budget (" +
                  std::to_string(budget + 1) +
                  " layers), and takes at most B = " + std::to_string(kMaxUnrolledBudget) +
                  "; use " + instead + " (its work does not grow with B), or a smaller budget");
}

namespace regret_detail {

using dd::kInf;
using dd::Value;

LeafValues leaf_value_iteration(const LeafGraph& g, bool adversarial, const Deadline& deadline,
                                const char* phase) {
  const std::uint32_t n = g.num_states();
  const std::uint32_t nc = std::uint32_t(g.resp_begin.size() - 1);
  // Reverse edges: target -> the states with a choice into it (the trap has none).
  const game::ReverseEdges rev = game::reverse_edges(
      g, [&](std::uint32_t, std::uint32_t r) { return g.resp_target[r] != kTrap; });
  auto q_of = [&](std::uint32_t c, const std::vector<Value>& w) {
    if (g.resp_begin[c] == g.resp_begin[c + 1]) return kInf;
    Value m = adversarial ? 0 : kInf;
    for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
      const Value v = g.resp_target[r] == kTrap ? kInf : w[g.resp_target[r]];
      if (adversarial) {
        if (v == kInf) return kInf;
        m = std::max(m, v);
      } else {
        m = std::min(m, v);
      }
    }
    return m;
  };
  LeafValues out;
  out.w.assign(n, kInf);
  std::vector<std::uint32_t> changed, cand;
  std::vector<std::pair<std::uint32_t, Value>> updates;
  for (std::uint32_t x = 0; x < n; ++x)
    if (g.is_leaf[x] && g.leaf_value[x] != kInf) {
      out.w[x] = g.leaf_value[x];
      changed.push_back(x);
    }
  std::vector<std::uint8_t> mark(n, 0);
  std::uint32_t k = 0;
  while (!changed.empty()) {
    deadline.check(phase);
    cand.clear();
    for (std::uint32_t t : changed)
      for (std::uint32_t i = rev.begin[t]; i < rev.begin[t + 1]; ++i)
        if (const std::uint32_t x = rev.choice_state[rev.choice[i]]; !mark[x]) {
          mark[x] = 1;
          cand.push_back(x);
        }
    updates.clear();
    for (std::uint32_t x : cand) {
      mark[x] = 0;
      Value best = kInf;
      for (std::uint32_t c = g.choice_begin[x]; c < g.choice_begin[x + 1]; ++c)
        best = std::min(best, q_of(c, out.w));
      if (best < out.w[x]) updates.emplace_back(x, best);
    }
    ++k;
    changed.clear();
    for (auto [x, v] : updates) {
      out.w[x] = v;
      changed.push_back(x);
    }
  }
  out.iterations = k;
  out.q.resize(nc);
  for (std::uint32_t c = 0; c < nc; ++c) out.q[c] = q_of(c, out.w);
  return out;
}

namespace {

std::vector<Value> sorted_values(const std::set<Value>& s) {
  return {s.begin(), s.end()};
}

void check_size(const RegretOptions& opt, std::uint64_t n) {
  if (opt.max_states && n > opt.max_states)
    throw Error(ErrorKind::memory_limit, "regret: more than " + std::to_string(opt.max_states) +
                                             " graph states (state limit)");
}

}  // namespace

std::int64_t UtilityGraph::find(std::uint32_t p, Value u) const {
  if (u < 0 || u > budget) return -1;
  auto it = index.find(std::uint64_t(p) * std::uint64_t(budget + 1) + std::uint64_t(u));
  return it == index.end() ? -1 : std::int64_t(it->second);
}

UtilityGraph build_graph_of_utility(const game::ProductGame& product, Value budget,
                                    std::int64_t c_max, const RegretOptions& opt) {
  const game::GameGraph& g = product.graph;
  UtilityGraph utility_graph;
  utility_graph.budget = budget;
  const std::uint64_t width = std::uint64_t(budget) + 1;
  std::vector<std::vector<std::uint32_t>> layer(std::size_t(budget) + 1);
  auto intern = [&](std::uint32_t p, Value u) {
    auto [it, fresh] = utility_graph.index.try_emplace(std::uint64_t(p) * width + std::uint64_t(u),
                                                       utility_graph.num_states());
    if (fresh) {
      utility_graph.prod.push_back(p);
      utility_graph.util.push_back(u);
      layer[std::size_t(u)].push_back(it->second);
      check_size(opt, utility_graph.prod.size());
    }
    return it->second;
  };
  utility_graph.initial = intern(g.initial, 0);
  // States are finalised in utility order; CSR rows are filled in the order states are
  // expanded, so keep a per-state row and assemble at the end.
  std::vector<std::uint32_t> row_choices(0), row_resp;  // scratch
  std::vector<std::vector<std::uint32_t>> rows;  // per state: [n_choices, (n_resp, targets...)...]
  Value max_u = 0;
  bool trap = false;
  std::set<Value> leaf_vals;
  std::uint64_t states = 0, leaves = 0, edges = 0;
  for (Value u = 0; u <= budget; ++u) {
    opt.deadline.check("graph of utility");
    auto& L = layer[std::size_t(u)];
    for (std::size_t i = 0; i < L.size(); ++i) {
      const std::uint32_t x = L[i];
      const std::uint32_t p = utility_graph.prod[x];
      max_u = std::max(max_u, u);
      if (rows.size() <= x) rows.resize(std::size_t(x) + 1);
      if (product.accepting[p]) {
        ++leaves;
        leaf_vals.insert(u);
        continue;
      }
      ++states;
      std::vector<std::uint32_t> row;
      for (std::uint32_t c = g.choice_begin[p]; c < g.choice_begin[p + 1]; ++c) {
        const Value u2 = add_exact(u, g.choice_cost[c]);
        const std::uint32_t nr = g.resp_begin[c + 1] - g.resp_begin[c];
        row.push_back(c);
        row.push_back(nr);
        // The reference stores one trap edge per over-budget action (its human codes are
        // collapsed), one edge per human response otherwise.
        edges += u2 > budget ? 1 : nr;
        for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
          if (u2 > budget) {
            trap = true;
            row.push_back(kTrap);
          } else {
            row.push_back(intern(g.resp_target[r], u2));
          }
        }
      }
      rows[x] = std::move(row);
    }
  }
  if (trap) max_u = std::max(max_u, budget);
  const std::uint32_t n = utility_graph.num_states();
  rows.resize(n);
  LeafGraph& lg = utility_graph.graph;
  lg.is_leaf.resize(n);
  lg.leaf_value.assign(n, kInf);
  for (std::uint32_t x = 0; x < n; ++x) {
    const auto& row = rows[x];
    lg.is_leaf[x] = product.accepting[utility_graph.prod[x]];
    if (lg.is_leaf[x]) lg.leaf_value[x] = utility_graph.util[x];
    for (std::size_t i = 0; i < row.size();) {
      utility_graph.choice_prod.push_back(row[i]);
      const std::uint32_t nr = row[i + 1];
      lg.resp_target.insert(lg.resp_target.end(), row.begin() + std::ptrdiff_t(i + 2),
                            row.begin() + std::ptrdiff_t(i + 2 + nr));
      lg.resp_begin.push_back(std::uint32_t(lg.resp_target.size()));
      i += 2 + nr;
    }
    lg.choice_begin.push_back(std::uint32_t(utility_graph.choice_prod.size()));
  }
  utility_graph.counts.states = states;
  utility_graph.counts.leaves = leaves;
  utility_graph.counts.edges = edges;
  utility_graph.counts.leaf_values = sorted_values(leaf_vals);
  utility_graph.counts.fp_layer = std::uint32_t(max_u + c_max);
  return utility_graph;
}

std::uint64_t BestResponseGraph::key(std::uint32_t x, Value b) {
  // b is kInf or in [0, B] with B < 2^31 (checked by the builder).
  const std::uint64_t bb = b == kInf ? 0xffffffffULL : std::uint64_t(b);
  return (std::uint64_t(x) << 32) | bb;
}

std::int64_t BestResponseGraph::find(std::uint32_t x, Value bv) const {
  auto it = index.find(key(x, bv));
  return it == index.end() ? -1 : std::int64_t(it->second);
}

BestResponseGraph build_graph_of_best_response(const UtilityGraph& utility_graph,
                                               std::span<const Value> best_alternative,
                                               std::int64_t c_max, const RegretOptions& opt,
                                               std::uint64_t states_before) {
  if (utility_graph.budget >= Value(0xffffffffLL))
    throw Error(ErrorKind::memory_limit, "regret: budget too large for the explicit engine");
  const LeafGraph& utility_leaves = utility_graph.graph;
  BestResponseGraph response_graph;
  std::vector<std::vector<std::uint32_t>> layer(std::size_t(utility_graph.budget) + 1);
  std::vector<std::vector<std::uint32_t>> rows;
  auto intern = [&](std::uint32_t x, Value b) {
    auto [it, fresh] = response_graph.index.try_emplace(
        BestResponseGraph::key(x, b), std::uint32_t(response_graph.utility_state.size()));
    if (fresh) {
      response_graph.utility_state.push_back(x);
      response_graph.b.push_back(b);
      layer[std::size_t(utility_graph.util[x])].push_back(it->second);
      check_size(opt, states_before + response_graph.utility_state.size());
    }
    return it->second;
  };
  response_graph.initial = intern(utility_graph.initial, kInf);
  Value max_u = 0;
  bool trap = false;
  std::set<Value> leaf_vals;
  std::uint64_t states = 0, leaves = 0, edges = 0;
  for (Value u = 0; u <= utility_graph.budget; ++u) {
    opt.deadline.check("graph of best response");
    auto& L = layer[std::size_t(u)];
    for (std::size_t i = 0; i < L.size(); ++i) {
      const std::uint32_t y = L[i];
      const std::uint32_t x = response_graph.utility_state[y];
      const Value b = response_graph.b[y];
      max_u = std::max(max_u, u);
      if (rows.size() <= y) rows.resize(std::size_t(y) + 1);
      if (utility_leaves.is_leaf[x]) {
        ++leaves;
        leaf_vals.insert(u - std::min(u, b));
        continue;
      }
      ++states;
      std::vector<std::uint32_t> row;
      for (std::uint32_t c = utility_leaves.choice_begin[x]; c < utility_leaves.choice_begin[x + 1];
           ++c) {
        const Value b2 = std::min(b, best_alternative[c]);
        const std::uint32_t nr = utility_leaves.resp_begin[c + 1] - utility_leaves.resp_begin[c];
        row.push_back(nr);
        const bool over =
            nr > 0 && utility_leaves.resp_target[utility_leaves.resp_begin[c]] == kTrap;
        edges += over ? 1 : nr;  // as in G^u: one trap edge per over-budget action
        for (std::uint32_t r = utility_leaves.resp_begin[c]; r < utility_leaves.resp_begin[c + 1];
             ++r) {
          const std::uint32_t t = utility_leaves.resp_target[r];
          if (t == kTrap) {
            trap = true;
            row.push_back(kTrap);
          } else {
            row.push_back(intern(t, b2));
          }
        }
      }
      rows[y] = std::move(row);
    }
  }
  if (trap) max_u = std::max(max_u, utility_graph.budget);
  const std::uint32_t n = std::uint32_t(response_graph.utility_state.size());
  rows.resize(n);
  LeafGraph& lg = response_graph.graph;
  lg.is_leaf.resize(n);
  lg.leaf_value.assign(n, kInf);
  std::uint32_t nchoices = 0;
  for (std::uint32_t y = 0; y < n; ++y) {
    const std::uint32_t x = response_graph.utility_state[y];
    lg.is_leaf[y] = utility_leaves.is_leaf[x];
    if (lg.is_leaf[y])
      lg.leaf_value[y] =
          utility_graph.util[x] - std::min(utility_graph.util[x], response_graph.b[y]);
    const auto& row = rows[y];
    for (std::size_t i = 0; i < row.size();) {
      const std::uint32_t nr = row[i];
      lg.resp_target.insert(lg.resp_target.end(), row.begin() + std::ptrdiff_t(i + 1),
                            row.begin() + std::ptrdiff_t(i + 1 + nr));
      lg.resp_begin.push_back(std::uint32_t(lg.resp_target.size()));
      ++nchoices;
      i += 1 + nr;
    }
    lg.choice_begin.push_back(nchoices);
  }
  response_graph.counts.states = states;
  response_graph.counts.leaves = leaves;
  response_graph.counts.edges = edges;
  response_graph.counts.leaf_values = sorted_values(leaf_vals);
  response_graph.counts.fp_layer = std::uint32_t(max_u + c_max);
  return response_graph;
}

std::int64_t max_robot_cost(const game::Arena& arena, const game::GameGraph& g) {
  std::int64_t m = 0;
  for (std::uint32_t op : arena.robot_ops) m = std::max(m, arena.cost(op));
  if (arena.robot_ops.empty())
    for (std::int64_t c : g.choice_cost) m = std::max(m, c);
  return m;
}

void check_input(const RegretInput& in, const char* engine) {
  if (!in.game) throw Error(ErrorKind::usage, std::string(engine) + ": needs the explicit game");
  for (std::int64_t c : in.game->graph.choice_cost)
    if (c < 1)
      throw Error(ErrorKind::usage,
                  "regret synthesis needs every robot action to cost at least 1 (found cost " +
                      std::to_string(c) + ")");
}

}  // namespace regret_detail
}  // namespace quasar::synth
