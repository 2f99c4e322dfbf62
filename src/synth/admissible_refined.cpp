// The refined ranking of admissible strategies (admissible_refined.hpp): four Dijkstra
// sweeps on restrictions of the game and one safety fixpoint, no unrolling.
#include "synth/admissible_refined.hpp"

#include <utility>

#include "synth/admissible_values.hpp"

namespace quasar::synth::admissible_detail {
namespace {

using game::TurnGame;

bool finite(std::int64_t x) {
  return x != kNoValue;
}

/// w + x == y with x, y finite (the edge keeps the value y).
bool keeps(std::int64_t w, std::int64_t x, std::int64_t y) {
  return finite(x) && finite(y) && x <= y && w == y - x;
}

/// Incoming edges per state (CSR) and the source of every edge.
struct Incoming {
  std::vector<std::uint32_t> begin, edge, src;
  explicit Incoming(const TurnGame& g) : begin(g.num_states() + 1, 0), edge(g.num_edges()) {
    src.resize(g.num_edges());
    for (std::uint32_t s = 0; s < g.num_states(); ++s)
      for (std::uint32_t e = g.edge_begin[s]; e < g.edge_begin[s + 1]; ++e) {
        src[e] = s;
        ++begin[g.edge_dst[e] + 1];
      }
    for (std::uint32_t s = 0; s < g.num_states(); ++s) begin[s + 1] += begin[s];
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::uint32_t e = 0; e < g.num_edges(); ++e) edge[fill[g.edge_dst[e]]++] = e;
  }
};

/// Shrinks `in` to the largest subset the robot can stay in forever: a robot state needs
/// an edge into it, a human state all its edges (targets end the play and stay).
void safety(const TurnGame& g, const Incoming& inc, std::vector<std::uint8_t>& in) {
  const std::uint32_t n = g.num_states();
  std::vector<std::uint32_t> count(n, 0), stack;
  auto drop = [&](std::uint32_t v) {
    in[v] = 0;
    stack.push_back(v);
  };
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!in[v] || g.target(v)) continue;
    for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e)
      count[v] += in[g.edge_dst[e]];
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!in[v] || g.target(v)) continue;
    const std::uint32_t degree = g.edge_begin[v + 1] - g.edge_begin[v];
    if (count[v] == 0 || (!g.eve[v] && count[v] < degree)) drop(v);
  }
  while (!stack.empty()) {
    const std::uint32_t u = stack.back();
    stack.pop_back();
    for (std::uint32_t i = inc.begin[u]; i < inc.begin[u + 1]; ++i) {
      const std::uint32_t p = inc.src[inc.edge[i]];
      if (!in[p] || g.target(p)) continue;
      if (!g.eve[p] || --count[p] == 0) drop(p);
    }
  }
}

/// The safe region (docs/semantics.md): the largest set of states from which the robot
/// can stay in the set forever while the target stays cooperatively reachable inside it.
/// Returns the membership and the cooperative values inside it.
std::pair<std::vector<std::uint8_t>, std::vector<std::int64_t>> safe_region(
    const TurnGame& g, const std::vector<std::int64_t>& cval, const Deadline& deadline) {
  const Incoming inc(g);
  std::vector<std::uint8_t> in(g.num_states()), keep(g.num_edges());
  for (std::uint32_t v = 0; v < g.num_states(); ++v) in[v] = finite(cval[v]);
  for (;;) {
    deadline.check("refined ranking (safe region)");
    safety(g, inc, in);
    for (std::uint32_t v = 0; v < g.num_states(); ++v)
      for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e)
        keep[e] = in[v] && in[g.edge_dst[e]];
    std::vector<std::int64_t> cs = restricted_values(g, false, keep);
    bool changed = false;
    for (std::uint32_t v = 0; v < g.num_states(); ++v)
      if (in[v] && !finite(cs[v])) in[v] = 0, changed = true;
    if (!changed) {
      for (std::uint32_t v = 0; v < g.num_states(); ++v)
        if (!in[v]) cs[v] = kNoValue;
      return {std::move(in), std::move(cs)};
    }
  }
}

}  // namespace

RefinedRanking refined_ranking(const TurnGame& g, const Deadline& deadline) {
  const std::uint32_t n = g.num_states();
  RefinedRanking r;
  r.aval = minmax_values(g, nullptr);
  r.cval = coop_values(g, nullptr);
  deadline.check("refined ranking");
  // Winning-cooperative: cooperative values along worst-case optimal robot moves.
  std::vector<std::uint8_t> keep(g.num_edges(), 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!finite(r.aval[v]) || g.target(v)) continue;
    for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e)
      keep[e] = !g.eve[v] || keeps(g.edge_weight[e], r.aval[g.edge_dst[e]], r.aval[v]);
  }
  r.wcoop = restricted_values(g, false, keep);
  const std::vector<std::uint8_t> optimal = keep;
  auto [safe, safe_coop] = safe_region(g, r.cval, deadline);
  r.safe_coop = std::move(safe_coop);
  // The hopeful game: no move from outside the losing region into it.
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e)
      keep[e] = !finite(r.cval[v]) || finite(r.cval[g.edge_dst[e]]);
  r.hope_aval = restricted_values(g, true, keep);
  r.region.resize(n);
  r.allowed.assign(g.num_edges(), 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    const RefinedRegion region = finite(r.aval[v])   ? RefinedRegion::winning
                                 : safe[v]           ? RefinedRegion::safe
                                 : finite(r.cval[v]) ? RefinedRegion::hopeful
                                                     : RefinedRegion::losing;
    r.region[v] = region;
    for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e) {
      const std::uint32_t d = g.edge_dst[e];
      const std::int64_t w = g.edge_weight[e];
      bool ok = true;
      if (!g.eve[v] || g.target(v)) {
        ok = !g.target(v);
      } else if (region == RefinedRegion::winning) {
        ok = optimal[e] && keeps(w, r.wcoop[d], r.wcoop[v]);
      } else if (region == RefinedRegion::safe) {
        ok = safe[d] && keeps(w, r.safe_coop[d], r.safe_coop[v]);
      } else if (region == RefinedRegion::hopeful) {
        ok = keep[e] && (!finite(r.hope_aval[v]) || keeps(w, r.hope_aval[d], r.hope_aval[v]));
      }
      r.allowed[e] = ok;
    }
  }
  return r;
}

PermissiveStrategy refined_strategy(const TurnGame& g, const RefinedRanking& ranking) {
  PermissiveStrategy out;
  std::vector<std::uint32_t> index(g.num_states(), UINT32_MAX);
  auto intern = [&](std::uint32_t v) {
    if (index[v] == UINT32_MAX) {
      index[v] = std::uint32_t(out.positions.size());
      out.positions.push_back({v, 0, kRefinedBudget + 2, false});
      out.moves.emplace_back();
    }
    return index[v];
  };
  intern(g.initial);
  for (std::size_t i = 0; i < out.positions.size(); ++i) {
    const std::uint32_t v = out.positions[i].state;
    if (g.target(v)) continue;
    std::vector<AllowedMove> moves;
    for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e)
      if (ranking.allowed[e]) moves.push_back({e, {intern(g.edge_dst[e])}});
    out.moves[i] = std::move(moves);
  }
  return out;
}

}  // namespace quasar::synth::admissible_detail
