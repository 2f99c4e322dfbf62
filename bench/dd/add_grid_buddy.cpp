// Grid shortest paths against BuDDy, which has no ADDs: BDD layers R_d = {cells at
// distance <= d}. Since the cost of a move is the weight of the cell entered,
//   R_d = R_{d-1} | OR_w (Post(R_{d-w}) & W_w),   W_w = {cells of weight w},
// with Post(S) the 4-neighbours of S (relational product + renaming next -> current).
#include <cstdint>
#include <vector>

#include "buddy_adapter.hpp"
#include "grid.hpp"

namespace quasar::bench {

namespace {
/// Membership of one cell in a BDD over the current cell variables (walks one path).
bool buddy_member(const bdd& f, const GridVars& gv, int x, int y) {
  std::vector<bool> value(std::size_t(gv.num_vars()), false);
  for (int j = 0; j < gv.bits; ++j) {
    value[std::size_t(gv.x_cur(j))] = (x >> j) & 1;
    value[std::size_t(gv.y_cur(j))] = (y >> j) & 1;
  }
  bdd g = f;
  while (g != bddtrue && g != bddfalse)
    g = value[std::size_t(bdd_var(g))] ? bdd_high(g) : bdd_low(g);
  return g == bddtrue;
}
}  // namespace

SideResult add_grid_buddy(int n, const Sizes& sizes) {
  SideResult r;
  const Grid grid(n);
  const GridVars gv{grid.bits};
  BuddySession session(gv.num_vars(), sizes);
  BuddyAdapter a;
  const double t0 = cpu_seconds();

  const bdd adj = grid_adjacency(a, gv, n);
  const bdd cur_set = a.make_set(gv.current());
  const auto pairs = a.make_pairs(gv.swap_pairs());
  const bdd valid = grid_valid(a, gv, n, false);
  auto ite = [](int v, const bdd& hi, const bdd& lo) { return bdd_ite(bdd_ithvar(v), hi, lo); };
  std::vector<bdd> weight_class(Grid::max_weight + 1);
  for (int w = 1; w <= Grid::max_weight; ++w)
    weight_class[std::size_t(w)] = grid_table<bdd>(
        gv, false,
        [&](int x, int y) { return (x < n && y < n && grid.at(x, y) == w) ? bddtrue : bddfalse; },
        ite);

  std::vector<bdd> layer{grid_table<bdd>(
      gv, false, [](int x, int y) { return (x == 0 && y == 0) ? bddtrue : bddfalse; }, ite)};
  std::vector<bdd> post;
  for (std::size_t d = 1;; ++d) {
    post.push_back(bdd_replace(bdd_appex(layer[d - 1], adj, bddop_and, cur_set), pairs.get()));
    bdd next = layer[d - 1];
    for (std::size_t w = 1; w <= Grid::max_weight && w <= d; ++w)
      next |= post[d - w] & weight_class[w];
    layer.push_back(next);
    if (next == valid) break;
    if (d >= Grid::max_weight && next == layer[d - Grid::max_weight]) break;
  }
  r.seconds = cpu_seconds() - t0;
  BuddySession::add_stats(r);
  r.extra.emplace_back("buddy_layers", double(layer.size()));

  // Distances: the first layer containing the cell (layers grow monotonically).
  r.detail.assign(std::size_t(n) * std::size_t(n), -1);
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y) {
      if (!buddy_member(layer.back(), gv, x, y)) continue;
      std::size_t lo = 0, hi = layer.size() - 1;
      while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (buddy_member(layer[mid], gv, x, y))
          hi = mid;
        else
          lo = mid + 1;
      }
      r.detail[std::size_t(x) * std::size_t(n) + std::size_t(y)] = std::int64_t(lo);
      r.count += double(lo);
    }
  return r;
}

}  // namespace quasar::bench
