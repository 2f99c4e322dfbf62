// Shared BDD constructions for the grid shortest-path benchmark (add-grid).
//
// A cell (x, y) is two `bits`-bit numbers. Variable order: the x bits most significant
// first, each current bit followed by its next-state copy, then the y bits likewise, so
// the adjacency relation (x' = x +- 1 or y' = y +- 1) stays small. Templates over the
// adapter (var, nvar, tru, fal, biimp, ite, and &, |, !).
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "bench.hpp"

namespace quasar::bench {

struct GridVars {
  int bits;
  int num_vars() const { return 4 * bits; }
  /// Position in the order of significance-j bit (j = 0 is the least significant).
  int pos(int j) const { return bits - 1 - j; }
  int x_cur(int j) const { return 2 * pos(j); }
  int x_next(int j) const { return 2 * pos(j) + 1; }
  int y_cur(int j) const { return 2 * bits + 2 * pos(j); }
  int y_next(int j) const { return 2 * bits + 2 * pos(j) + 1; }
  /// Current variables in order (x msb..lsb, y msb..lsb) and the next -> current swap.
  std::vector<int> current() const {
    std::vector<int> v;
    for (int j = bits - 1; j >= 0; --j) v.push_back(x_cur(j));
    for (int j = bits - 1; j >= 0; --j) v.push_back(y_cur(j));
    return v;
  }
  std::vector<std::pair<int, int>> swap_pairs() const {
    std::vector<std::pair<int, int>> p;
    for (int v = 0; v < num_vars(); v += 2) {
      p.emplace_back(v + 1, v);
      p.emplace_back(v, v + 1);
    }
    return p;
  }
};

/// {(a, b) : b = a + 1} over the numbers whose bit j is variable a_of(j) / b_of(j).
template <class Adapter, class AOf, class BOf>
auto grid_succ(Adapter& a, int bits, AOf a_of, BOf b_of) {
  auto res = a.fal();
  for (int k = 0; k < bits; ++k) {
    auto term = a.nvar(a_of(k)) & a.var(b_of(k));
    for (int j = 0; j < k; ++j) term = term & a.var(a_of(j)) & a.nvar(b_of(j));
    for (int j = k + 1; j < bits; ++j) term = term & a.biimp(a.var(a_of(j)), a.var(b_of(j)));
    res = res | term;
  }
  return res;
}

template <class Adapter, class AOf, class BOf>
auto grid_equal(Adapter& a, int bits, AOf a_of, BOf b_of) {
  auto res = a.tru();
  for (int j = 0; j < bits; ++j) res = res & a.biimp(a.var(a_of(j)), a.var(b_of(j)));
  return res;
}

/// {v : v < bound}, built from the least significant bit up.
template <class Adapter, class VOf>
auto grid_less(Adapter& a, int bits, VOf v_of, long bound) {
  if (bound >= (1L << bits)) return a.tru();
  auto res = a.fal();  // v == bound on the bits seen so far: not less
  for (int j = 0; j < bits; ++j) {
    if ((bound >> j) & 1)
      res = a.nvar(v_of(j)) | res;
    else
      res = a.nvar(v_of(j)) & res;
  }
  return res;
}

/// Valid cells (x < n and y < n), over current or next variables.
template <class Adapter>
auto grid_valid(Adapter& a, const GridVars& gv, int n, bool next) {
  auto xv = [&](int j) { return next ? gv.x_next(j) : gv.x_cur(j); };
  auto yv = [&](int j) { return next ? gv.y_next(j) : gv.y_cur(j); };
  return grid_less(a, gv.bits, xv, n) & grid_less(a, gv.bits, yv, n);
}

/// The 4-neighbour move relation between valid cells: current -> next.
template <class Adapter>
auto grid_adjacency(Adapter& a, const GridVars& gv, int n) {
  const int b = gv.bits;
  auto xc = [&](int j) { return gv.x_cur(j); };
  auto xn = [&](int j) { return gv.x_next(j); };
  auto yc = [&](int j) { return gv.y_cur(j); };
  auto yn = [&](int j) { return gv.y_next(j); };
  auto x_step = grid_succ(a, b, xc, xn) | grid_succ(a, b, xn, xc);
  auto y_step = grid_succ(a, b, yc, yn) | grid_succ(a, b, yn, yc);
  auto x_same = grid_equal(a, b, xc, xn);
  auto y_same = grid_equal(a, b, yc, yn);
  return ((x_step & y_same) | (x_same & y_step)) & grid_valid(a, gv, n, false) &
         grid_valid(a, gv, n, true);
}

/// A diagram over the current (or next) cell variables from a table: leaf(x, y) gives the
/// terminal for a cell (x, y < 2^bits, including invalid ones), ite(var, hi, lo) a node.
template <class T, class Leaf, class Ite>
T grid_table(const GridVars& gv, bool next, Leaf leaf, Ite ite) {
  const int b = gv.bits;
  std::function<T(int, int, int)> rec = [&](int level, int x, int y) -> T {
    if (level == 2 * b) return leaf(x, y);
    const bool is_x = level < b;
    const int j = is_x ? b - 1 - level : 2 * b - 1 - level;  // significance of this bit
    const int var =
        is_x ? (next ? gv.x_next(j) : gv.x_cur(j)) : (next ? gv.y_next(j) : gv.y_cur(j));
    T lo = rec(level + 1, x, y);
    T hi = is_x ? rec(level + 1, x | (1 << j), y) : rec(level + 1, x, y | (1 << j));
    return ite(var, hi, lo);
  };
  return rec(0, 0, 0);
}

}  // namespace quasar::bench
