// The refined ranking (--objective admissible --ranking refined): per state the moves of
// the top-ranked memoryless strategies, against brute force over every memoryless robot
// strategy of random games, and certified by the independent checker (which rejects one
// extra or one missing move).
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "common/error.hpp"
#include "refined_brute.hpp"
#include "synth/admissible.hpp"
#include "synth/admissible_check.hpp"

namespace quasar::synth {
namespace {

using game::TurnEdge;
using game::TurnGame;

/// Random games with cycles (so that the human can block forever), robot edges of cost
/// >= 1 unless `zero_robot`, human edges of cost 0 or more.
TurnGame random_game(std::mt19937_64& rng, bool zero_robot) {
  const std::uint32_t n = 3 + std::uint32_t(rng() % 5);
  std::vector<std::string> names;
  std::vector<std::uint8_t> eve(n), acc(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    names.push_back("s" + std::to_string(i));
    eve[i] = rng() % 2;
  }
  const std::uint32_t t = 1 + std::uint32_t(rng() % (n - 1));
  eve[t] = 1, acc[t] = 1;
  std::vector<TurnEdge> edges;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (s == t) continue;
    const std::uint32_t k = std::uint32_t(rng() % 4);  // 0: a dead end
    for (std::uint32_t j = 0; j < k; ++j) {
      const std::int64_t w = std::int64_t(rng() % 3) + (eve[s] && !zero_robot ? 1 : 0);
      edges.push_back({s, std::uint32_t(rng() % n), w});
    }
  }
  return game::make_turn_game(names, eve, acc, 0, edges);
}

AdmissibleResult refined(const TurnGame& g) {
  AdmissibleOptions o;
  o.ranking = AdmissibleRanking::refined;
  return solve_admissible(g, o);
}

std::string moves_text(const TurnGame& g, const std::set<std::uint32_t>& s) {
  std::string out = "{";
  for (auto e : s) out += " " + g.names[g.edge_dst[e]];
  return out + " }";
}

/// Robot moves per state of the permissive strategy (reachable states only).
std::vector<std::set<std::uint32_t>> engine_moves(const TurnGame& g, const AdmissibleResult& r) {
  std::vector<std::set<std::uint32_t>> out(g.num_states());
  for (std::size_t i = 0; i < r.strategy.positions.size(); ++i)
    if (g.eve[r.strategy.positions[i].state])
      for (const auto& m : r.strategy.moves[i]) out[r.strategy.positions[i].state].insert(m.edge);
  return out;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr int kGames = 2500;  // about 10x slower under ASan+UBSan (docs/testing.md)
#else
constexpr int kGames = 10000;
#endif

TEST(AdmissibleRefined, RandomGamesMatchBruteForce) {
  std::mt19937_64 rng(2410);
  int games = 0, per_region[4] = {0, 0, 0, 0};
  for (int attempt = 0; games < kGames && attempt < 10 * kGames; ++attempt) {
    const TurnGame g = random_game(rng, false);
    ASSERT_TRUE(testing::robot_cycles_positive(g));
    const auto brute = testing::refined_brute(g, 4000);
    if (!brute) continue;
    ++games;
    const auto r = refined(g);
    ASSERT_EQ(r.regions.size(), g.num_states());
    const auto engine = engine_moves(g, r);
    std::vector<std::uint8_t> reached(g.num_states(), 0);
    for (const auto& p : r.strategy.positions) reached[p.state] = 1;
    for (std::uint32_t v = 0; v < g.num_states(); ++v) {
      ASSERT_EQ(int(r.regions[v]), brute->region[v]) << "attempt " << attempt << " state " << v;
      if (!reached[v] || !g.eve[v] || g.target(v)) continue;
      ++per_region[brute->region[v]];
      ASSERT_EQ(engine[v], brute->moves[v])
          << "attempt " << attempt << " state " << g.names[v] << " region " << brute->region[v]
          << ": engine " << moves_text(g, engine[v]) << ", brute force "
          << moves_text(g, brute->moves[v]);
    }
    const auto check = check_refined(g, r.strategy);
    ASSERT_TRUE(check.ok) << check.message;
  }
  EXPECT_EQ(games, kGames);
  // Every region's rule is exercised many times.
  for (int k = 0; k < 4; ++k) EXPECT_GT(per_region[k], kGames / 100) << "region " << k;
  std::cout << "[refined] robot states per region: " << per_region[0] << " " << per_region[1] << " "
            << per_region[2] << " " << per_region[3] << "\n";
}

// With zero-cost robot cycles there is no brute force (memoryless strategies can loop);
// the checker still re-derives every state's moves.
TEST(AdmissibleRefined, CheckerCertifiesAndRejectsOneMove) {
  std::mt19937_64 rng(4573);
  int added = 0, removed = 0;
  for (int i = 0; i < 2000; ++i) {
    const TurnGame g = random_game(rng, i % 2 == 0);
    const auto r = refined(g);
    const auto ok = check_refined(g, r.strategy);
    ASSERT_TRUE(ok.ok) << i << ": " << ok.message;
    for (std::size_t p = 0; p < r.strategy.positions.size(); ++p) {
      const auto v = r.strategy.positions[p].state;
      if (!g.eve[v] || g.target(v)) continue;
      const auto& ms = r.strategy.moves[p];
      for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e) {
        if (std::any_of(ms.begin(), ms.end(), [&](const AllowedMove& m) { return m.edge == e; }))
          continue;
        // A move to a state that has a position (else the successor itself is wrong).
        std::uint32_t to = UINT32_MAX;
        for (std::size_t q = 0; q < r.strategy.positions.size(); ++q)
          if (r.strategy.positions[q].state == g.edge_dst[e]) to = std::uint32_t(q);
        if (to == UINT32_MAX) continue;
        PermissiveStrategy bad = r.strategy;
        bad.moves[p].push_back({e, {to}});
        const auto c = check_refined(g, bad);
        EXPECT_FALSE(c.ok) << i;
        EXPECT_NE(c.message.find("which the refined ranking does not"), std::string::npos)
            << c.message;
        ++added;
        break;
      }
      if (!ms.empty()) {
        PermissiveStrategy bad = r.strategy;
        bad.moves[p].pop_back();
        const auto c = check_refined(g, bad);
        EXPECT_FALSE(c.ok) << i;
        ++removed;
      }
      break;
    }
  }
  EXPECT_GT(added, 150);
  EXPECT_GT(removed, 300);
}

// The three regions on one small game: s0 can force the target (winning); at h the human
// may block forever (back to r) but cannot make the task impossible (safe); at q the human
// can send the play to the dead end z (hopeful).
TEST(AdmissibleRefined, RegionsOnAHandMadeGame) {
  // 0 r (robot), 1 h (human), 2 T (target), 3 q (human), 4 z (robot dead end), 5 w (robot)
  const TurnGame g = game::make_turn_game(
      {"r", "h", "T", "q", "z", "w"}, {1, 0, 1, 0, 1, 1}, {0, 0, 1, 0, 0, 0}, 0,
      {{0, 1, 1}, {0, 3, 1}, {1, 0, 0}, {1, 2, 0}, {3, 2, 0}, {3, 4, 0}, {5, 2, 4}, {5, 0, 1}});
  const auto r = refined(g);
  EXPECT_EQ(r.regions[0], RefinedRegion::safe);
  EXPECT_EQ(r.regions[3], RefinedRegion::hopeful);
  EXPECT_EQ(r.regions[4], RefinedRegion::losing);
  EXPECT_EQ(r.regions[5], RefinedRegion::winning);
  const auto moves = engine_moves(g, r);
  // r: via h (safe: the human can only delay) — not via q, although both cost 1 with help.
  EXPECT_EQ(moves[0], (std::set<std::uint32_t>{0}));
  EXPECT_FALSE(r.value.has_value());
  EXPECT_EQ(r.coop_value, 1);
  EXPECT_TRUE(check_refined(g, r.strategy).ok);
}

TEST(AdmissibleRefined, OnlyForTheAdmissibleObjective) {
  const TurnGame g = game::make_turn_game({"a", "T"}, {1, 1}, {0, 1}, 0, {{0, 1, 1}});
  AdmissibleOptions o;
  o.ranking = AdmissibleRanking::refined;
  o.objective = AdmissibleObjective::best_effort;
  EXPECT_THROW(solve_admissible(g, o), Error);
}

}  // namespace
}  // namespace quasar::synth
