// Test helper: the refined ranking (docs/semantics.md §8 "Refined ranking") by brute force
// over every memoryless robot strategy of a small game, straight from the strategy-level
// definitions (worst case, cooperative cost, safety of one strategy σ from a state), sharing
// no code with the engine. Exact when every cycle through a robot state costs > 0
// (`robot_cycles_positive`).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include "game/turn_game.hpp"

namespace quasar::synth::testing {

inline constexpr std::int64_t kBruteInf = INT64_MAX;

/// Whether every cycle through a robot state has a positive cost.
inline bool robot_cycles_positive(const game::TurnGame& g) {
  const std::uint32_t n = g.num_states();
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!g.eve[v]) continue;
    std::vector<std::uint8_t> seen(n, 0);
    std::vector<std::uint32_t> stack{v};
    while (!stack.empty()) {  // states reachable from v along zero-cost edges
      const std::uint32_t u = stack.back();
      stack.pop_back();
      if (g.target(u)) continue;
      for (std::uint32_t e = g.edge_begin[u]; e < g.edge_begin[u + 1]; ++e) {
        if (g.edge_weight[e] != 0) continue;
        if (g.edge_dst[e] == v) return false;
        if (!seen[g.edge_dst[e]]) seen[g.edge_dst[e]] = 1, stack.push_back(g.edge_dst[e]);
      }
    }
  }
  return true;
}

struct RefinedBrute {
  std::vector<int> region;                     ///< 0 winning, 1 safe, 2 hopeful, 3 losing
  std::vector<std::set<std::uint32_t>> moves;  ///< per robot state: the top-ranked σ(v)
};

namespace detail {

/// Per state, the values of one memoryless strategy σ (edge per robot state).
struct Induced {
  const game::TurnGame& g;
  const std::vector<std::uint32_t>& sigma;  ///< edge index, UINT32_MAX: none
  const std::vector<std::uint8_t>* keep;    ///< edges a play may use (null: all)

  bool usable(std::uint32_t e) const { return !keep || (*keep)[e]; }
  template <class F>
  void each(std::uint32_t u, F f) const {  // the edges σ leaves open at u
    if (g.target(u)) return;
    if (g.eve[u]) {
      if (sigma[u] != UINT32_MAX) f(sigma[u]);
      return;
    }
    for (std::uint32_t e = g.edge_begin[u]; e < g.edge_begin[u + 1]; ++e) f(e);
  }
  /// Cost against the worst human: a state is finite once every open edge leads to a
  /// finite one (then every play from it reaches a target).
  std::vector<std::int64_t> worst() const {
    const std::uint32_t n = g.num_states();
    std::vector<std::int64_t> x(n, kBruteInf);
    for (std::uint32_t v = 0; v < n; ++v)
      if (g.target(v)) x[v] = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::uint32_t u = 0; u < n; ++u) {
        if (x[u] != kBruteInf) continue;
        std::int64_t m = -1;
        bool all = true;
        each(u, [&](std::uint32_t e) {
          const std::int64_t y = x[g.edge_dst[e]];
          if (!usable(e) && g.eve[u]) all = false;
          if (!usable(e)) return;
          if (y == kBruteInf)
            all = false;
          else
            m = std::max(m, y + g.edge_weight[e]);
        });
        if (all && m >= 0) x[u] = m, changed = true;
      }
    }
    return x;
  }
  std::vector<std::int64_t> coop() const {
    const std::uint32_t n = g.num_states();
    std::vector<std::int64_t> x(n, kBruteInf);
    for (std::uint32_t v = 0; v < n; ++v)
      if (g.target(v)) x[v] = 0;
    for (std::uint32_t round = 0; round <= n; ++round)
      for (std::uint32_t u = 0; u < n; ++u)
        each(u, [&](std::uint32_t e) {
          if (usable(e) && x[g.edge_dst[e]] != kBruteInf)
            x[u] = std::min(x[u], x[g.edge_dst[e]] + g.edge_weight[e]);
        });
    return x;
  }
  /// Every state reachable from u under σ (u included).
  std::vector<std::uint8_t> reach(std::uint32_t u) const {
    std::vector<std::uint8_t> seen(g.num_states(), 0);
    std::vector<std::uint32_t> stack{u};
    seen[u] = 1;
    while (!stack.empty()) {
      const std::uint32_t x = stack.back();
      stack.pop_back();
      each(x, [&](std::uint32_t e) {
        if (!seen[g.edge_dst[e]]) seen[g.edge_dst[e]] = 1, stack.push_back(g.edge_dst[e]);
      });
    }
    return seen;
  }
};

}  // namespace detail

/// nullopt when the game has more than max_strategies memoryless robot strategies.
inline std::optional<RefinedBrute> refined_brute(const game::TurnGame& g,
                                                 std::size_t max_strategies) {
  const std::uint32_t n = g.num_states();
  std::vector<std::uint32_t> choosers;
  std::size_t total = 1;
  for (std::uint32_t v = 0; v < n; ++v)
    if (g.eve[v] && !g.target(v) && g.edge_begin[v] < g.edge_begin[v + 1]) {
      choosers.push_back(v);
      total *= g.edge_begin[v + 1] - g.edge_begin[v];
      if (total > max_strategies) return std::nullopt;
    }
  std::vector<std::vector<std::uint32_t>> all;
  for (std::size_t i = 0; i < total; ++i) {
    std::vector<std::uint32_t> s(n, UINT32_MAX);
    std::size_t k = i;
    for (std::uint32_t v : choosers) {
      const std::uint32_t d = g.edge_begin[v + 1] - g.edge_begin[v];
      s[v] = g.edge_begin[v] + std::uint32_t(k % d);
      k /= d;
    }
    all.push_back(std::move(s));
  }
  const std::size_t m = all.size();
  std::vector<std::vector<std::int64_t>> worst(m), coop(m), hope(m);
  std::vector<std::vector<std::uint8_t>> safe(m, std::vector<std::uint8_t>(n));
  for (std::size_t i = 0; i < m; ++i) {
    const detail::Induced ind{g, all[i], nullptr};
    worst[i] = ind.worst();
    coop[i] = ind.coop();
    for (std::uint32_t u = 0; u < n; ++u) {
      const auto r = ind.reach(u);
      bool ok = true;
      for (std::uint32_t x = 0; x < n; ++x) ok = ok && (!r[x] || coop[i][x] != kBruteInf);
      safe[i][u] = ok;
    }
  }
  std::vector<std::int64_t> aval(n, kBruteInf), cval(n, kBruteInf);
  for (std::size_t i = 0; i < m; ++i)
    for (std::uint32_t u = 0; u < n; ++u)
      aval[u] = std::min(aval[u], worst[i][u]), cval[u] = std::min(cval[u], coop[i][u]);
  // The hopeful game: the plays that never move from outside the losing region into it.
  std::vector<std::uint8_t> keep(g.num_edges());
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e)
      keep[e] = cval[v] == kBruteInf || cval[g.edge_dst[e]] != kBruteInf;
  for (std::size_t i = 0; i < m; ++i) hope[i] = detail::Induced{g, all[i], &keep}.worst();
  RefinedBrute out;
  out.region.assign(n, 3);
  out.moves.resize(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    bool some_safe = false;
    for (std::size_t i = 0; i < m; ++i) some_safe = some_safe || safe[i][v];
    out.region[v] = aval[v] != kBruteInf ? 0 : some_safe ? 1 : cval[v] != kBruteInf ? 2 : 3;
  }
  for (std::uint32_t v : choosers) {
    std::vector<std::size_t> cand;  // the class of σ the ranking keeps at v
    std::int64_t best = kBruteInf;
    auto rank = [&](auto in_class, auto score) {
      for (std::size_t i = 0; i < m; ++i)
        if (in_class(i)) best = std::min(best, score(i));
      for (std::size_t i = 0; i < m; ++i)
        if (in_class(i) && score(i) == best) cand.push_back(i);
    };
    auto coop_at_v = [&](std::size_t i) { return coop[i][v]; };
    if (out.region[v] == 0) {  // worst-case optimal from every winning state, then coop
      rank(
          [&](std::size_t i) {
            for (std::uint32_t u = 0; u < n; ++u)
              if (aval[u] != kBruteInf && worst[i][u] != aval[u]) return false;
            return true;
          },
          coop_at_v);
    } else if (out.region[v] == 1) {
      rank([&](std::size_t i) { return safe[i][v] != 0; }, coop_at_v);
    } else if (out.region[v] == 2) {
      rank([](std::size_t) { return true; }, [&](std::size_t i) { return hope[i][v]; });
      if (best == kBruteInf) {  // no hope of forcing it: every move out of the losing region
        cand.clear();
        for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e)
          if (keep[e]) out.moves[v].insert(e);
      }
    } else {
      for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e) out.moves[v].insert(e);
    }
    for (std::size_t i : cand) out.moves[v].insert(all[i][v]);
  }
  return out;
}

}  // namespace quasar::synth::testing
