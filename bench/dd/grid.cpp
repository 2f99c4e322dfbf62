// The grid instance and the reference Dijkstra for add-grid.
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "bench.hpp"

namespace quasar::bench {

Grid::Grid(int size) : n(size) {
  bits = 1;
  while ((1 << bits) < n) ++bits;
  weight.resize(std::size_t(n) * std::size_t(n));
  // splitmix64 of the cell index: fixed, reproducible weights 1..max_weight.
  for (std::size_t i = 0; i < weight.size(); ++i) {
    std::uint64_t z = (i + 1) * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    weight[i] = 1 + int(z % std::uint64_t(max_weight));
  }
}

std::vector<std::int64_t> grid_dijkstra(const Grid& g) {
  const int n = g.n;
  std::vector<std::int64_t> dist(std::size_t(n) * std::size_t(n), -1);
  using Item = std::pair<std::int64_t, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[0] = 0;
  q.emplace(0, 0);
  while (!q.empty()) {
    auto [d, cell] = q.top();
    q.pop();
    if (d != dist[std::size_t(cell)]) continue;
    const int x = cell / n, y = cell % n;
    const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
      const int to = nx * n + ny;
      const std::int64_t nd = d + g.at(nx, ny);
      if (dist[std::size_t(to)] < 0 || nd < dist[std::size_t(to)]) {
        dist[std::size_t(to)] = nd;
        q.emplace(nd, to);
      }
    }
  }
  return dist;
}

}  // namespace quasar::bench
