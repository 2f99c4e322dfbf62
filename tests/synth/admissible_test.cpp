// Admissible / admissible-winning / best-effort engines on small games: both backends
// agree, and on games whose unrolled tree is small the permissive strategy equals the
// brute-force union of the admissible strategies' actions at every history.
#include <gtest/gtest.h>

#include <random>

#include "synth/admissible.hpp"
#include "admissible_brute.hpp"

namespace quasar::synth {
namespace {

using game::TurnEdge;
using game::TurnGame;

TurnGame random_game(std::mt19937_64& rng, bool zero_cycles_ok, std::uint32_t min_states = 3,
                     std::uint32_t spread = 3) {
  const std::uint32_t n = min_states + std::uint32_t(rng() % spread);
  std::vector<std::string> names;
  std::vector<std::uint8_t> eve(n), acc(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    names.push_back("s" + std::to_string(i));
    eve[i] = rng() % 2;
  }
  const std::uint32_t t = 1 + std::uint32_t(rng() % (n - 1));
  eve[t] = 1, acc[t] = 1;
  if (rng() % 4 == 0) acc[(t % (n - 1)) + 1] = 1;  // sometimes an adam-owned accepting state
  std::vector<TurnEdge> edges;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (s == t) continue;
    const std::uint32_t k = 1 + std::uint32_t(rng() % 3);
    for (std::uint32_t j = 0; j < k; ++j) {
      const std::int64_t w = zero_cycles_ok ? std::int64_t(rng() % 3) : 1 + std::int64_t(rng() % 3);
      edges.push_back({s, std::uint32_t(rng() % n), eve[s] ? w : std::int64_t(rng() % 2) * w});
    }
  }
  return game::make_turn_game(names, eve, acc, 0, edges);
}

bool same(const PermissiveStrategy& a, const PermissiveStrategy& b) {
  if (a.positions != b.positions || a.moves.size() != b.moves.size()) return false;
  for (std::size_t i = 0; i < a.moves.size(); ++i) {
    if (a.moves[i].size() != b.moves[i].size()) return false;
    for (std::size_t j = 0; j < a.moves[i].size(); ++j)
      if (a.moves[i][j].edge != b.moves[i][j].edge ||
          a.moves[i][j].successors != b.moves[i][j].successors)
        return false;
  }
  return true;
}

AdmissibleResult solve(const TurnGame& g, AdmissibleObjective o, std::int64_t b,
                       AdmissibleBackend backend) {
  AdmissibleOptions opt;
  opt.objective = o;
  opt.budget = b;
  opt.backend = backend;
  return solve_admissible(g, opt);
}

struct BruteForceRun {
  int games = 0, admissible_winning = 0, restricted = 0;
};

/// Solves `games` random games whose history tree is small (at most max_nodes nodes and
/// max_strategies robot strategies) with both backends, and compares with brute force.
BruteForceRun brute_force_random(std::uint64_t seed, int games, std::uint32_t min_states,
                                 std::uint32_t spread, std::int64_t max_budget,
                                 std::size_t max_nodes, std::size_t max_strategies) {
  std::mt19937_64 rng(seed);
  BruteForceRun run;
  for (int attempts = 1; run.games < games && attempts < 200000; ++attempts) {
    const TurnGame g = random_game(rng, attempts % 5 == 0, min_states, spread);
    const std::int64_t b = std::int64_t(rng() % std::uint64_t(max_budget + 1));
    const auto tree = testing::history_tree(g, b, max_nodes);
    if (!tree) continue;
    testing::BruteForce bf(*tree, b);
    if (!bf.enumerate(max_strategies)) continue;
    for (auto o : {AdmissibleObjective::admissible, AdmissibleObjective::admissible_winning}) {
      const bool winning = o == AdmissibleObjective::admissible_winning;
      const auto fast = solve(g, o, b, AdmissibleBackend::fast);
      const auto unrolled = solve(g, o, b, AdmissibleBackend::unrolled);
      EXPECT_TRUE(same(fast.strategy, unrolled.strategy)) << "seed " << seed << " attempt " << attempts;
      EXPECT_EQ(fast.value, unrolled.value);
      const auto adm = bf.admissible(winning);
      EXPECT_EQ(fast.exists, !winning || !adm.empty());
      if (!fast.exists) continue;
      EXPECT_FALSE(adm.empty());  // admissible strategies always exist
      const std::string diff = testing::compare_with_engine(g, *tree, bf, adm, fast.strategy);
      EXPECT_EQ(diff, "") << "seed " << seed << " attempt " << attempts << ", budget " << b
                          << (winning ? ", admissible-winning" : ", admissible");
      if (!diff.empty()) return run;
      run.admissible_winning += winning;
      run.restricted += adm.size() < bf.size();
    }
    ++run.games;
  }
  return run;
}

TEST(Admissible, RandomGamesMatchBruteForce) {
  const auto run = brute_force_random(23, 1000, 3, 3, 6, 80, 300);
  EXPECT_EQ(run.games, 1000);
  EXPECT_GT(run.admissible_winning, 200);
  EXPECT_GT(run.restricted, 300);  // games where some strategy is dominated
}

TEST(Admissible, LargerRandomGamesMatchBruteForce) {
  const auto run = brute_force_random(41, 300, 4, 4, 9, 400, 3000);
  EXPECT_EQ(run.games, 300);
}

// Zero-cost cycles make the history tree infinite (no brute force); the backends must
// still agree and terminate.
TEST(Admissible, BackendsAgreeWithZeroCostCycles) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const TurnGame g = random_game(rng, true);
    const std::int64_t b = std::int64_t(rng() % 8);
    for (auto o : {AdmissibleObjective::admissible, AdmissibleObjective::admissible_winning,
                   AdmissibleObjective::best_effort}) {
      const auto fast = solve(g, o, b, AdmissibleBackend::fast);
      const auto unrolled = solve(g, o, b, AdmissibleBackend::unrolled);
      ASSERT_TRUE(same(fast.strategy, unrolled.strategy)) << i;
      ASSERT_EQ(fast.value, unrolled.value) << i;
      ASSERT_EQ(fast.coop_value, unrolled.coop_value) << i;
    }
  }
}

}  // namespace
}  // namespace quasar::synth
