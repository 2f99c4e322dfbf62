// quasar::game::detail parallel runs — the one way the explicit pipeline uses threads: a
// range of work items split into contiguous runs, one per thread, each writing only its own
// output; the caller then merges the runs in order, so results never depend on the count.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace quasar::game::detail {

/// Calls fn(run, begin, end) for runs 0..R-1 splitting [0, n) in order, R = min(threads, n)
/// (at least 1), run 0 on the calling thread. Rethrows the first run's exception (in run
/// order) after every run finished.
template <class Fn>
void parallel_runs(unsigned threads, std::size_t n, Fn&& fn) {
  const std::size_t runs = std::max<std::size_t>(1, std::min<std::size_t>(threads, n));
  if (runs == 1) {
    fn(std::size_t{0}, std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(runs);
  auto one = [&](std::size_t r) {
    try {
      fn(r, n * r / runs, n * (r + 1) / runs);
    } catch (...) {
      errors[r] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(runs - 1);
  for (std::size_t r = 1; r < runs; ++r) pool.emplace_back(one, r);
  one(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// The default thread count: the machine's (std::thread::hardware_concurrency, 1 if unknown).
inline unsigned machine_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

}  // namespace quasar::game::detail
