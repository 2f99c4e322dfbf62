// Values per human bound on the counter-free product (see bound_sweep.hpp).
#include "play/bound_sweep.hpp"

#include <algorithm>
#include <functional>
#include <queue>

#include "common/checked.hpp"

namespace quasar::play {
namespace {

using game::GameGraph;
using game::ProductGame;
using Values = std::vector<dd::Value>;

struct Shape {
  std::vector<std::uint32_t> owner;                    ///< state of each choice
  std::vector<std::uint32_t> pass_begin, pass_choice;  ///< choices whose pass enters a state
};

Shape shape_of(const ProductGame& p) {
  const GameGraph& g = p.graph;
  Shape s;
  s.owner.resize(g.num_choices());
  for (std::uint32_t x = 0; x < g.num_states(); ++x)
    for (std::uint32_t c = g.choice_begin[x]; c < g.choice_begin[x + 1]; ++c) s.owner[c] = x;
  s.pass_begin.assign(std::size_t(g.num_states()) + 1, 0);
  auto pass = [&](std::uint32_t c) {
    const std::uint32_t r = g.resp_begin[c];
    return r < g.resp_begin[c + 1] && g.resp_op[r] == game::kNoMove ? std::int64_t(r) : -1;
  };
  for (std::uint32_t c = 0; c < g.num_choices(); ++c)
    if (pass(c) >= 0) ++s.pass_begin[g.resp_target[std::size_t(pass(c))] + 1];
  for (std::size_t i = 1; i < s.pass_begin.size(); ++i) s.pass_begin[i] += s.pass_begin[i - 1];
  s.pass_choice.resize(s.pass_begin.back());
  std::vector<std::uint32_t> fill(s.pass_begin.begin(), s.pass_begin.end() - 1);
  for (std::uint32_t c = 0; c < g.num_choices(); ++c)
    if (pass(c) >= 0) s.pass_choice[fill[g.resp_target[std::size_t(pass(c))]]++] = c;
  return s;
}

/// One layer: V(x) = 0 at accepting x, else min over choices c of cost(c) + join(V(pass),
/// fixed(c)), fixed(c) = the human moves' values on the previous layer (max for min-max,
/// min for coop; no previous layer = no moves). join = max / min. Both joins are
/// nondecreasing and, with costs ≥ 0, never below V(pass), so Dijkstra order is exact.
Values layer(const ProductGame& p, const Shape& s, const Values* prev, bool coop,
             const Deadline& deadline) {
  const GameGraph& g = p.graph;
  const dd::Value none = coop ? dd::kInf : 0;  // the neutral element of the join
  std::vector<dd::Value> fixed(g.num_choices(), none);
  if (prev)
    for (std::uint32_t c = 0; c < g.num_choices(); ++c)
      for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r)
        if (g.resp_op[r] != game::kNoMove) {
          const dd::Value v = (*prev)[g.resp_target[r]];
          fixed[c] = coop ? std::min(fixed[c], v) : std::max(fixed[c], v);
        }
  Values dist(g.num_states(), dd::kInf);
  using Item = std::pair<dd::Value, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  for (std::uint32_t x = 0; x < g.num_states(); ++x)
    if (p.accepting[x]) dist[x] = 0, pq.push({0, x});
  auto cost = [&](std::uint32_t c) { return std::max<std::int64_t>(0, g.choice_cost[c]); };
  // A helping human's move is a start of its own, independent of the pass; so is a choice
  // without a pass (the human must move).
  for (std::uint32_t c = 0; c < g.num_choices(); ++c)
    if (coop || (prev && !(g.resp_begin[c] < g.resp_begin[c + 1] &&
                           g.resp_op[g.resp_begin[c]] == game::kNoMove))) {
      const dd::Value v = add_saturating(cost(c), fixed[c]);
      if (v < dist[s.owner[c]]) dist[s.owner[c]] = v, pq.push({v, s.owner[c]});
    }
  std::size_t pops = 0;
  while (!pq.empty()) {
    const auto [d, q] = pq.top();
    pq.pop();
    if (d != dist[q]) continue;
    if ((++pops & 0xfff) == 0) deadline.check("bound sweep");
    for (std::uint32_t i = s.pass_begin[q]; i < s.pass_begin[q + 1]; ++i) {
      const std::uint32_t c = s.pass_choice[i];
      const dd::Value v = add_saturating(cost(c), coop ? d : std::max(d, fixed[c]));
      if (v < dist[s.owner[c]]) dist[s.owner[c]] = v, pq.push({v, s.owner[c]});
    }
  }
  return dist;
}

}  // namespace

BoundSweep sweep_human_bound(const game::ExplicitGame& unbounded, const game::DfaView& dfa,
                             std::uint32_t max_k, const Deadline& deadline) {
  game::ExploreOptions eo;
  eo.deadline = deadline;
  const ProductGame p = game::build_product(unbounded, dfa, eo);
  const Shape s = shape_of(p);
  BoundSweep out;
  Values minmax, coop;
  for (std::uint32_t k = 0; k <= max_k; ++k) {
    Values m = layer(p, s, k ? &minmax : nullptr, false, deadline);
    Values c = layer(p, s, k ? &coop : nullptr, true, deadline);
    const bool same = k > 0 && m == minmax && c == coop;
    out.points.push_back({k, m[p.graph.initial], c[p.graph.initial]});
    if (same) {
      out.stable = true;
      break;
    }
    if (m[p.graph.initial] == dd::kInf) break;
    minmax = std::move(m);
    coop = std::move(c);
  }
  return out;
}

}  // namespace quasar::play
