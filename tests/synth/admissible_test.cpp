// Admissible / admissible-winning / best-effort engines on small games: both backends
// agree, and on games whose unrolled tree is small the permissive strategy equals the
// brute-force union of the admissible strategies' actions at every history.
#include "synth/admissible.hpp"

#include <gtest/gtest.h>

#include <random>

#include "admissible_brute.hpp"
#include "synth/admissible_check.hpp"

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
      EXPECT_TRUE(same(fast.strategy, unrolled.strategy))
          << "seed " << seed << " attempt " << attempts;
      EXPECT_EQ(fast.value, unrolled.value);
      const auto adm = bf.admissible(winning);
      EXPECT_EQ(fast.exists, !winning || !adm.empty());
      if (!fast.exists) continue;
      EXPECT_FALSE(adm.empty());  // admissible strategies always exist
      const std::string diff = testing::compare_with_engine(g, *tree, bf, adm, fast.strategy);
      EXPECT_EQ(diff, "") << "seed " << seed << " attempt " << attempts << ", budget " << b
                          << (winning ? ", admissible-winning" : ", admissible");
      if (!diff.empty()) return run;
      const auto check = check_admissible(g, o, b, false, fast.strategy);
      EXPECT_TRUE(check.ok) << check.message;
      run.admissible_winning += winning;
      run.restricted += adm.size() < bf.size();
    }
    ++run.games;
  }
  return run;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr int kScale = 1;  // about 10x slower under ASan+UBSan: fewer games (docs/testing.md)
#else
constexpr int kScale = 0;
#endif

TEST(Admissible, RandomGamesMatchBruteForce) {
  const int games = kScale ? 150 : 1000;
  const auto run = brute_force_random(23, games, 3, 3, 6, 80, 300);
  EXPECT_EQ(run.games, games);
  EXPECT_GT(run.admissible_winning, games / 5);
  EXPECT_GT(run.restricted, games * 3 / 10);  // games where some strategy is dominated
}

TEST(Admissible, LargerRandomGamesMatchBruteForce) {
  const int games = kScale ? 30 : 300;
  const auto run = brute_force_random(41, games, 4, 4, 9, 400, 3000);
  EXPECT_EQ(run.games, games);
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

// The memory matters: r can finish at 5 for sure, or go to the human state u, who either
// ends the play (z is a dead end) or lets the robot decide at g: finish at 3 if the human
// helps (a1), or surely at 10, or at 7 with help (a2). Reached through u, the promise made
// at r (finish below 5) is still open at g — only a1 keeps it; g's own adversarial value
// (10) would also allow a2 and the sure 10, which are dominated by r's sure 5.
TEST(Admissible, OpenPromiseRestrictsLaterChoices) {
  // 0 r, 1 T, 2 u, 3 z, 4 g, 5 a1, 6 a2
  const TurnGame g = game::make_turn_game({"r", "T", "u", "z", "g", "a1", "a2"},
                                          {1, 1, 0, 1, 1, 0, 0}, {0, 1, 0, 0, 0, 0, 0}, 0,
                                          {{0, 1, 5},
                                           {0, 2, 0},
                                           {2, 3, 0},
                                           {2, 4, 0},
                                           {4, 5, 0},
                                           {4, 1, 10},
                                           {4, 6, 0},
                                           {5, 1, 3},
                                           {5, 3, 0},
                                           {6, 1, 7},
                                           {6, 3, 0}});
  const std::int64_t b = 12;
  const auto r = solve(g, AdmissibleObjective::admissible, b, AdmissibleBackend::fast);
  const auto by = allowed_by_state(g, r.strategy);
  EXPECT_EQ(by[0], (std::vector<std::uint32_t>{1, 2}));  // r: the sure 5, or the gamble
  EXPECT_EQ(by[4], (std::vector<std::uint32_t>{5}));     // g: only a1
  const auto tree = testing::history_tree(g, b, 1000);
  ASSERT_TRUE(tree);
  testing::BruteForce bf(*tree, b);
  ASSERT_TRUE(bf.enumerate(1000));
  EXPECT_EQ(testing::compare_with_engine(g, *tree, bf, bf.admissible(false), r.strategy), "");
  EXPECT_EQ(bf.admissible(false).size(), 2u);
}

// The checker certifies every emitted strategy and rejects one that allows a single
// dominated move, or that misses an admissible one.
TEST(AdmissibleChecker, RejectsOneDominatedMove) {
  std::mt19937_64 rng(99);
  int rejected = 0, removed = 0;
  for (int i = 0; i < 1000; ++i) {
    const TurnGame g = random_game(rng, i % 3 == 0);
    const std::int64_t b = std::int64_t(rng() % 8);
    for (auto o : {AdmissibleObjective::admissible, AdmissibleObjective::admissible_winning,
                   AdmissibleObjective::best_effort}) {
      const auto r = solve(g, o, b, AdmissibleBackend::fast);
      const auto ok = check_admissible(g, o, b, false, r.strategy);
      ASSERT_TRUE(ok.ok) << i << ": " << ok.message;
      // Add one move the strategy does not allow at a robot position.
      bool mutated = false;
      for (std::size_t p = 0; p < r.strategy.positions.size() && !mutated; ++p) {
        const auto v = r.strategy.positions[p].state;
        if (!g.eve[v] || g.target(v) || r.strategy.positions[p].cost > b) continue;
        for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1] && !mutated; ++e) {
          const auto& ms = r.strategy.moves[p];
          if (std::any_of(ms.begin(), ms.end(), [&](const AllowedMove& m) { return m.edge == e; }))
            continue;
          PermissiveStrategy bad = r.strategy;
          bad.moves[p].push_back({e, {}});
          const auto c = check_admissible(g, o, b, false, bad);
          EXPECT_FALSE(c.ok) << i;
          EXPECT_NE(c.message.find("no admissible strategy takes there"), std::string::npos)
              << c.message;
          mutated = true;
          ++rejected;
        }
      }
      for (std::size_t p = 0; p < r.strategy.positions.size(); ++p)
        if (g.eve[r.strategy.positions[p].state] && !r.strategy.moves[p].empty()) {
          PermissiveStrategy bad = r.strategy;
          bad.moves[p].pop_back();
          EXPECT_FALSE(check_admissible(g, o, b, false, bad).ok) << i;
          ++removed;
          break;
        }
    }
  }
  EXPECT_GT(rejected, 500);
  EXPECT_GT(removed, 500);
}

}  // namespace
}  // namespace quasar::synth
