// Grid shortest paths with our ADDs, min/plus Bellman-Ford:
//   D'(y) = min(D(y), W(y) + min_x (D(x) + A(x, y))),
// A = adjacency as an ADD (0 on moves, +inf elsewhere), W = weight of the cell entered,
// the min over x an abstraction, and the result renamed next -> current.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "grid.hpp"
#include "ours_adapter.hpp"

namespace quasar::bench {

SideResult add_grid_ours(int n, const Sizes& sizes) {
  SideResult r;
  const Grid grid(n);
  const GridVars gv{grid.bits};
  dd::Manager m(ours_options(sizes));
  m.new_vars(std::size_t(gv.num_vars()));
  OursAdapter a{m};
  const double t0 = cpu_seconds();

  const dd::Add moves = m.add_from_bdd(grid_adjacency(a, gv, n), 0, dd::kInf);
  const dd::VarSet cur_set = a.make_set(gv.current());
  const dd::Permutation swap = a.make_pairs(gv.swap_pairs());
  auto ite = [&](int v, const dd::Add& hi, const dd::Add& lo) {
    return m.ite(m.var(dd::Var(v)), hi, lo);
  };
  // Weight of the cell entered, over the next-state variables.
  const dd::Add weight = grid_table<dd::Add>(
      gv, true,
      [&](int x, int y) { return (x < n && y < n) ? m.add_const(grid.at(x, y)) : m.add_inf(); },
      ite);
  dd::Add dist = grid_table<dd::Add>(
      gv, false, [&](int x, int y) { return (x == 0 && y == 0) ? m.add_const(0) : m.add_inf(); },
      ite);
  int iterations = 0;
  for (;;) {
    ++iterations;
    dd::Add step = m.abstract(dd::AddOp::min, dist + moves, cur_set) + weight;
    dd::Add next = dd::min(dist, m.permute(step, swap));
    if (next == dist) break;
    dist = next;
  }
  r.seconds = cpu_seconds() - t0;
  r.extra.emplace_back("iterations", iterations);
  r.extra.emplace_back("ours_result_nodes", double(m.node_count(dist)));
  add_ours_stats(r, m.stats());

  r.detail.assign(std::size_t(n) * std::size_t(n), -1);
  // A plain bool array: std::vector<bool> is not contiguous.
  const std::size_t nv = std::size_t(gv.num_vars());
  std::unique_ptr<bool[]> value(new bool[nv]());
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y) {
      for (int j = 0; j < gv.bits; ++j) {
        value[std::size_t(gv.x_cur(j))] = (x >> j) & 1;
        value[std::size_t(gv.y_cur(j))] = (y >> j) & 1;
      }
      const dd::Value d = m.eval(dist, std::span<const bool>(value.get(), nv));
      if (d == dd::kInf) continue;
      r.detail[std::size_t(x) * std::size_t(n) + std::size_t(y)] = d;
      r.count += double(d);
    }
  return r;
}

}  // namespace quasar::bench
