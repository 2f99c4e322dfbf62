// N-queens constructions, written once as templates over a small library adapter so that
// ours and BuDDy execute exactly the same sequence of operations.
//
// Adapter requirements: `B var(int)`, `B nvar(int)`, `B tru()`, `B fal()`; B supports
// &, |, ! and ==. Square (r, c) is variable r * n + c.
#pragma once

#include <cstdlib>

namespace quasar::bench {

inline bool queens_attacks(int r1, int c1, int r2, int c2) {
  return r1 == r2 || c1 == c2 || std::abs(r1 - r2) == std::abs(c1 - c2);
}

/// bdd-benchmark "rows": S(i,j) is the cube "queen on (i,j), none on a square it attacks",
/// built bottom-up (last square first), R(i) = OR_j S(i,j), board = AND_i R(i).
template <class Adapter>
auto queens_rows(Adapter& a, int n) {
  auto square = [&](int i, int j) {
    auto acc = a.tru();
    for (int r = n - 1; r >= 0; --r)
      for (int c = n - 1; c >= 0; --c) {
        if (r == i && c == j)
          acc = a.var(r * n + c) & acc;
        else if (queens_attacks(i, j, r, c))
          acc = a.nvar(r * n + c) & acc;
      }
    return acc;
  };
  auto row = [&](int i) {
    auto out = square(i, 0);
    for (int j = 1; j < n; ++j) out = out | square(i, j);
    return out;
  };
  auto board = row(0);
  for (int i = 1; i < n; ++i) board = board & row(i);
  return board;
}

/// BuDDy's classic `queen` example: first "a queen in every row", then for each square
/// (in row-major order) the four groups of implications "queen here => no queen there"
/// (same row, same column, each diagonal), each group conjoined on its own and the four
/// conjoined into the board.
template <class Adapter>
auto queens_classic(Adapter& a, int n) {
  auto x = [&](int r, int c) { return a.var(r * n + c); };
  auto board = a.tru();
  for (int r = 0; r < n; ++r) {
    auto some = a.fal();
    for (int c = 0; c < n; ++c) some = some | x(r, c);
    board = board & some;
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      auto not_here = !x(i, j);
      // "here => !there" is (!here | !there).
      auto same_row = a.tru(), same_col = a.tru(), diag_up = a.tru(), diag_down = a.tru();
      for (int l = 0; l < n; ++l)
        if (l != j) same_row = same_row & (not_here | !x(i, l));
      for (int k = 0; k < n; ++k)
        if (k != i) same_col = same_col & (not_here | !x(k, j));
      for (int k = 0; k < n; ++k) {
        const int l = k - i + j;
        if (k != i && l >= 0 && l < n) diag_up = diag_up & (not_here | !x(k, l));
      }
      for (int k = 0; k < n; ++k) {
        const int l = i + j - k;
        if (k != i && l >= 0 && l < n) diag_down = diag_down & (not_here | !x(k, l));
      }
      board = board & (((same_row & same_col) & diag_up) & diag_down);
    }
  return board;
}

/// Known solution counts (OEIS A000170) for n = 0..15.
inline double queens_expected(int n) {
  static const double known[] = {1,  1,   0,   0,    2,     10,    4,      40,
                                 92, 352, 724, 2680, 14200, 73712, 365596, 2279184};
  return (n >= 0 && n < 16) ? known[n] : -1.0;
}

}  // namespace quasar::bench
