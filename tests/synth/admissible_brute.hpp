// Test helper: admissibility by brute force, straight from the definitions, sharing no
// code with the engine's values. The budget-unrolled game is expanded into its tree of
// histories (finite when every cycle has a positive cost); every robot strategy (one
// choice per history it reaches) is enumerated; σ' dominates σ when it costs no more
// against every human strategy and less against one — decided on the tree without
// enumerating human strategies (the human's choices in disjoint subtrees are
// independent). Then the robot actions of the admissible strategies at every history
// are compared with the positions of the engine's permissive strategy.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "game/turn_game.hpp"
#include "synth/admissible.hpp"

namespace quasar::synth::testing {

struct HistoryTree {
  std::vector<std::uint32_t> state;
  std::vector<std::int64_t> cost;
  std::vector<std::vector<std::uint32_t>> child;  ///< per node, aligned with the edges
  std::vector<std::int64_t> payoff;               ///< terminal: total or B + 1; else -1
  std::vector<std::uint8_t> eve;                  ///< robot decides here
};

/// nullopt when the tree would exceed max_nodes (a zero-cost cycle makes it infinite).
inline std::optional<HistoryTree> history_tree(const game::TurnGame& g, std::int64_t b,
                                               std::size_t max_nodes) {
  HistoryTree t;
  auto make = [&](std::uint32_t s, std::int64_t c) {
    t.state.push_back(s);
    t.cost.push_back(c);
    t.child.emplace_back();
    const bool end = c > b || g.target(s) || g.edge_begin[s] == g.edge_begin[s + 1];
    t.payoff.push_back(!end ? -1 : (c <= b && g.target(s)) ? c : b + 1);
    t.eve.push_back(!end && g.eve[s]);
    return std::uint32_t(t.state.size() - 1);
  };
  make(g.initial, 0);
  for (std::uint32_t n = 0; n < t.state.size(); ++n) {
    if (t.payoff[n] >= 0) continue;
    const std::uint32_t s = t.state[n];
    for (std::uint32_t e = g.edge_begin[s]; e < g.edge_begin[s + 1]; ++e) {
      if (t.state.size() >= max_nodes) return std::nullopt;
      const std::uint32_t c = make(g.edge_dst[e], std::min(t.cost[n] + g.edge_weight[e], b + 1));
      t.child[n].push_back(c);
    }
  }
  return t;
}

/// A robot strategy: the child index chosen at each robot node it reaches (-1 elsewhere).
using TreeStrategy = std::vector<std::int16_t>;

class BruteForce {
 public:
  BruteForce(const HistoryTree& t, std::int64_t b) : t_(t), b_(b) {}

  /// All strategies, or false if more than max_strategies.
  bool enumerate(std::size_t max_strategies) {
    std::vector<TreeStrategy> acc{TreeStrategy(t_.state.size(), -1)};
    if (!extend(0, acc, max_strategies)) return false;
    all_ = std::move(acc);
    lo_.assign(all_.size(), {});
    hi_.assign(all_.size(), {});
    for (std::size_t i = 0; i < all_.size(); ++i) ranges(i);
    return true;
  }
  std::size_t size() const { return all_.size(); }

  /// Indices of the non-dominated strategies (winning_only: among those that finish within
  /// B against every human; empty if there is none).
  std::vector<std::size_t> admissible(bool winning_only) const {
    std::vector<std::size_t> cand;
    for (std::size_t i = 0; i < all_.size(); ++i)
      if (!winning_only || hi_[i][0] <= b_) cand.push_back(i);
    std::vector<std::size_t> out;
    for (std::size_t i : cand) {
      bool dominated = false;
      for (std::size_t j : cand)
        if (j != i && leq(j, i, 0) && strict(j, i, 0)) {
          dominated = true;
          break;
        }
      if (!dominated) out.push_back(i);
    }
    return out;
  }
  const TreeStrategy& strategy(std::size_t i) const { return all_[i]; }

 private:
  bool extend(std::uint32_t n, std::vector<TreeStrategy>& acc, std::size_t cap) const {
    if (t_.payoff[n] >= 0) return true;
    if (t_.eve[n]) {
      std::vector<TreeStrategy> out;
      for (std::size_t i = 0; i < t_.child[n].size(); ++i) {
        std::vector<TreeStrategy> part = acc;
        for (auto& s : part) s[n] = std::int16_t(i);
        if (!extend(t_.child[n][i], part, cap)) return false;
        out.insert(out.end(), part.begin(), part.end());
        if (out.size() > cap) return false;
      }
      acc = std::move(out);
      return true;
    }
    for (std::uint32_t c : t_.child[n])
      if (!extend(c, acc, cap)) return false;
    return acc.size() <= cap;
  }
  void ranges(std::size_t i) {
    lo_[i].assign(t_.state.size(), 0);
    hi_[i].assign(t_.state.size(), 0);
    for (std::size_t m = t_.state.size(); m-- > 0;) {  // children have larger indices
      if (t_.payoff[m] >= 0) {
        lo_[i][m] = hi_[i][m] = t_.payoff[m];
      } else if (t_.eve[m]) {
        if (all_[i][m] < 0) continue;  // not reached by strategy i
        const std::uint32_t c = t_.child[m][std::size_t(all_[i][m])];
        lo_[i][m] = lo_[i][c], hi_[i][m] = hi_[i][c];
      } else {
        std::int64_t lo = INT64_MAX, hi = INT64_MIN;
        for (std::uint32_t c : t_.child[m])
          lo = std::min(lo, lo_[i][c]), hi = std::max(hi, hi_[i][c]);
        lo_[i][m] = lo, hi_[i][m] = hi;
      }
    }
  }
  /// Strategy j costs no more than strategy i against every human, from node n.
  bool leq(std::size_t j, std::size_t i, std::uint32_t n) const {
    if (t_.payoff[n] >= 0) return true;
    if (t_.eve[n]) {
      const auto cj = all_[j][n], ci = all_[i][n];
      if (cj == ci) return leq(j, i, t_.child[n][std::size_t(ci)]);
      return hi_[j][t_.child[n][std::size_t(cj)]] <= lo_[i][t_.child[n][std::size_t(ci)]];
    }
    for (std::uint32_t c : t_.child[n])
      if (!leq(j, i, c)) return false;
    return true;
  }
  /// Given leq(j, i, n): j costs less against some human.
  bool strict(std::size_t j, std::size_t i, std::uint32_t n) const {
    if (t_.payoff[n] >= 0) return false;
    if (t_.eve[n]) {
      const auto cj = all_[j][n], ci = all_[i][n];
      if (cj == ci) return strict(j, i, t_.child[n][std::size_t(ci)]);
      return lo_[j][t_.child[n][std::size_t(cj)]] < hi_[i][t_.child[n][std::size_t(ci)]];
    }
    for (std::uint32_t c : t_.child[n])
      if (strict(j, i, c)) return true;
    return false;
  }

  const HistoryTree& t_;
  std::int64_t b_;
  std::vector<TreeStrategy> all_;
  std::vector<std::vector<std::int64_t>> lo_, hi_;
};

/// Compares, at every robot node of the tree, the edges of the admissible strategies with
/// the edges the engine allows at the positions that history can be in. Returns "" if
/// they agree, else a description of the first difference. `per_node` (optional) gets
/// the brute-force sets per robot node.
inline std::string compare_with_engine(const game::TurnGame& g, const HistoryTree& t,
                                       const BruteForce& bf,
                                       const std::vector<std::size_t>& admissible,
                                       const PermissiveStrategy& ps) {
  const std::size_t n = t.state.size();
  std::vector<std::set<std::uint32_t>> brute(n), engine(n);
  for (std::size_t i : admissible)
    for (std::size_t m = 0; m < n; ++m)
      if (bf.strategy(i)[m] >= 0)
        brute[m].insert(g.edge_begin[t.state[m]] + std::uint32_t(bf.strategy(i)[m]));
  std::vector<std::set<std::uint32_t>> at(n);  // engine positions per node
  if (!ps.positions.empty()) at[0].insert(0);
  for (std::size_t m = 0; m < n; ++m) {
    if (t.payoff[m] >= 0) continue;
    for (std::uint32_t p : at[m])
      for (const auto& mv : ps.moves[p]) {
        const std::uint32_t idx = mv.edge - g.edge_begin[t.state[m]];
        if (t.eve[m]) engine[m].insert(mv.edge);
        for (std::uint32_t s : mv.successors) at[t.child[m][idx]].insert(s);
      }
  }
  for (std::size_t m = 0; m < n; ++m) {
    if (!t.eve[m] || brute[m] == engine[m]) continue;
    auto list = [&](const std::set<std::uint32_t>& s) {
      std::string out = "{";
      for (auto e : s) out += " " + g.names[g.edge_dst[e]];
      return out + " }";
    };
    std::string path;
    for (std::size_t x = m;;) {  // the history, leaf first
      path = g.names[t.state[x]] + "(" + std::to_string(t.cost[x]) + ") " + path;
      if (x == 0) break;
      for (std::size_t y = 0; y < n; ++y)
        if (std::find(t.child[y].begin(), t.child[y].end(), x) != t.child[y].end()) {
          x = y;
          break;
        }
    }
    return "history " + path + ": brute force " + list(brute[m]) + ", engine " + list(engine[m]);
  }
  return "";
}

}  // namespace quasar::synth::testing
