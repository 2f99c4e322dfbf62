// Milner's scheduler (as in BuDDy's `milner` example): n cyclers in a ring; cycler i has
// c_i (may start), t_i (task running), h_i (holds the token), each with a next-state copy.
// Variable order per cycler: c, c', t, t', h, h' (6 variables, interleaved).
//
// Adapter requirements (besides those of queens.hpp): `B biimp(B, B)`, `S make_set(const
// std::vector<int>&)`, `P make_pairs(const std::vector<std::pair<int,int>>&)` (from -> to), `B
// relprod(const B&, const B&, const S&)` (exists S. f & g), `B replace(const B&, const P&)`.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "bench.hpp"

namespace quasar::bench {

struct MilnerVars {
  int n;
  int c(int i) const { return 6 * i; }
  int t(int i) const { return 6 * i + 2; }
  int h(int i) const { return 6 * i + 4; }
  static int next(int v) { return v + 1; }
};

template <class Adapter>
struct MilnerModel {
  decltype(std::declval<Adapter&>().tru()) init, trans;
};

/// Builds the initial state and the monolithic transition relation.
template <class Adapter>
MilnerModel<Adapter> milner_model(Adapter& a, int n) {
  const MilnerVars v{n};
  // x_j <-> x'_j for every cycler j except `skip` (skip = n: none skipped).
  auto unchanged = [&](int (MilnerVars::*field)(int) const, int skip) {
    auto res = a.tru();
    for (int j = 0; j < n; ++j)
      if (j != skip) {
        const int x = (v.*field)(j);
        res = res & a.biimp(a.var(x), a.var(x + 1));
      }
    return res;
  };
  MilnerModel<Adapter> mdl;
  mdl.init = a.var(v.c(0)) & a.nvar(v.h(0)) & a.nvar(v.t(0));
  for (int i = 1; i < n; ++i)
    mdl.init = mdl.init & a.nvar(v.c(i)) & a.nvar(v.h(i)) & a.nvar(v.t(i));

  mdl.trans = a.fal();
  for (int i = 0; i < n; ++i) {
    const int nxt = (i + 1) % n;
    // Cycler i starts its task and takes the token.
    auto start = a.var(v.c(i)) & a.nvar(v.c(i) + 1) & a.var(v.t(i) + 1) & a.nvar(v.t(i)) &
                 a.var(v.h(i) + 1) & unchanged(&MilnerVars::c, i) & unchanged(&MilnerVars::t, i) &
                 unchanged(&MilnerVars::h, i);
    // Cycler i passes the token on: the next cycler may start.
    auto pass = a.var(v.h(i)) & a.nvar(v.h(i) + 1) & a.var(v.c(nxt) + 1) &
                unchanged(&MilnerVars::c, nxt) & unchanged(&MilnerVars::h, i) &
                unchanged(&MilnerVars::t, n);
    // Cycler i's task ends.
    auto end = a.var(v.t(i)) & a.nvar(v.t(i) + 1) & unchanged(&MilnerVars::t, i) &
               unchanged(&MilnerVars::h, n) & unchanged(&MilnerVars::c, n);
    mdl.trans = mdl.trans | (start | pass) | end;
  }
  return mdl;
}

/// Forward reachability: R := R | rename(exists current. R & T). Also reports the number
/// of image steps and the CPU time spent building the model.
template <class Adapter>
auto milner_reach(Adapter& a, int n, int* iterations, double* model_seconds) {
  const double t0 = cpu_seconds();
  auto mdl = milner_model(a, n);
  *model_seconds = cpu_seconds() - t0;
  std::vector<int> current;
  std::vector<std::pair<int, int>> next_to_current;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      current.push_back(6 * i + 2 * k);
      // A swap (a bijection); the image has no current variables, so this is next -> current.
      next_to_current.emplace_back(6 * i + 2 * k + 1, 6 * i + 2 * k);
      next_to_current.emplace_back(6 * i + 2 * k, 6 * i + 2 * k + 1);
    }
  auto cur_set = a.make_set(current);
  auto pairs = a.make_pairs(next_to_current);
  auto reach = mdl.init;
  int it = 0;
  for (;;) {
    ++it;
    auto img = a.replace(a.relprod(reach, mdl.trans, cur_set), pairs);
    auto next = reach | img;
    if (next == reach) break;
    reach = next;
  }
  *iterations = it;
  return reach;
}

/// The same model enumerated explicitly (state = 3n bits: c_i, t_i, h_i at 3i, 3i+1,
/// 3i+2), for checking the symbolic counts on small n.
inline std::uint64_t milner_explicit_states(int n) {
  auto bit = [](std::uint64_t s, int k) { return (s >> k) & 1u; };
  auto c = [](int i) { return 3 * i; };
  auto t = [](int i) { return 3 * i + 1; };
  auto h = [](int i) { return 3 * i + 2; };
  std::vector<std::uint8_t> seen(std::size_t{1} << (3 * n), 0);
  std::vector<std::uint64_t> todo{std::uint64_t{1} << c(0)};
  seen[todo[0]] = 1;
  std::uint64_t count = 0;
  while (!todo.empty()) {
    const std::uint64_t s = todo.back();
    todo.pop_back();
    ++count;
    auto push = [&](std::uint64_t x) {
      if (!seen[x]) {
        seen[x] = 1;
        todo.push_back(x);
      }
    };
    for (int i = 0; i < n; ++i) {
      if (bit(s, c(i)) && !bit(s, t(i)))  // start
        push((s & ~(std::uint64_t{1} << c(i))) | (std::uint64_t{1} << t(i)) |
             (std::uint64_t{1} << h(i)));
      if (bit(s, h(i)))  // pass the token
        push((s & ~(std::uint64_t{1} << h(i))) | (std::uint64_t{1} << c((i + 1) % n)));
      if (bit(s, t(i))) push(s & ~(std::uint64_t{1} << t(i)));  // task ends
    }
  }
  return count;
}

}  // namespace quasar::bench
