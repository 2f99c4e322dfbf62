// The papers' toy games (../shared/reference/admissible/) as quasar-game/1 files: the
// loader, and admissible / admissible-winning strategies equal to brute force at every
// budget from the cooperative value to past the adversarial value.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "../synth/admissible_brute.hpp"
#include "../synth/refined_brute.hpp"
#include "common/error.hpp"
#include "io/game_file.hpp"
#include "io/json_text.hpp"
#include "synth/admissible.hpp"
#include "synth/admissible_check.hpp"

namespace quasar::io {
namespace {

namespace fs = std::filesystem;
using synth::AdmissibleObjective;

const std::string kDir = std::string(QUASAR_SHARED_DIR) + "/reference/admissible/";

synth::AdmissibleResult solve(const game::TurnGame& g, AdmissibleObjective o, std::int64_t b,
                              synth::AdmissibleBackend backend = synth::AdmissibleBackend::fast) {
  synth::AdmissibleOptions opt;
  opt.objective = o;
  opt.budget = b;
  opt.backend = backend;
  return synth::solve_admissible(g, opt);
}

std::string by_state_text(const game::TurnGame& g, const synth::PermissiveStrategy& ps) {
  const auto by = synth::allowed_by_state(g, ps);
  std::string out;
  for (std::uint32_t s = 0; s < g.num_states(); ++s) {
    if (by[s].empty() || g.edge_begin[s + 1] - g.edge_begin[s] < 2) continue;  // choices only
    out += (out.empty() ? "" : "; ") + g.names[s] + "->";
    for (std::size_t i = 0; i < by[s].size(); ++i) out += (i ? "," : "") + g.names[by[s][i]];
  }
  return out.empty() ? "(no choice)" : out;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t kMaxNodes = 1000, kMaxStrategies = 500;  // docs/testing.md
constexpr int kMinBruteForced = 25;
#else
constexpr std::size_t kMaxNodes = 4000, kMaxStrategies = 3000;
constexpr int kMinBruteForced = 40;
#endif

TEST(AdmissibleGames, ToyGamesMatchBruteForce) {
  int brute_forced = 0, total = 0;
  for (const auto& entry : fs::directory_iterator(kDir)) {
    if (entry.path().extension() != ".json") continue;
    const game::TurnGame g = read_game_file(entry.path().string());
    const auto coop = synth::cooperative_value(g);
    ASSERT_TRUE(coop.has_value()) << entry.path();
    const auto adv = synth::min_budget(g);
    // From the cooperative value to past the adversarial value (or 6 more when the task
    // cannot be forced at any budget).
    const std::int64_t last = adv ? *adv + 1 : *coop + 6;
    for (std::int64_t b = *coop; b <= last; ++b)
      for (auto o : {AdmissibleObjective::admissible, AdmissibleObjective::admissible_winning}) {
        ++total;
        const bool winning = o == AdmissibleObjective::admissible_winning;
        const auto r = solve(g, o, b);
        const auto u = solve(g, o, b, synth::AdmissibleBackend::unrolled);
        EXPECT_EQ(r.strategy.positions, u.strategy.positions);
        const auto check = synth::check_admissible(g, o, b, false, r.strategy);
        EXPECT_TRUE(check.ok) << check.message;
        const auto tree = synth::testing::history_tree(g, b, kMaxNodes);
        std::string status = "engine only (history tree too large)";
        if (tree) {
          synth::testing::BruteForce bf(*tree, b);
          if (bf.enumerate(kMaxStrategies)) {
            const auto adm = bf.admissible(winning);
            EXPECT_EQ(r.exists, !winning || !adm.empty());
            if (r.exists) {
              EXPECT_EQ(synth::testing::compare_with_engine(g, *tree, bf, adm, r.strategy), "")
                  << entry.path().filename() << " budget " << b;
            }
            status = "brute force " + std::to_string(adm.size()) + "/" + std::to_string(bf.size()) +
                     " strategies admissible";
            ++brute_forced;
          }
        }
        std::cout << "[toy] " << entry.path().stem().string() << " B=" << b << " "
                  << (winning ? "admissible-winning" : "admissible") << ": "
                  << (r.exists ? by_state_text(g, r.strategy) : "none (no winning strategy)")
                  << " | value " << (r.value ? std::to_string(*r.value) : "-") << ", positions "
                  << r.strategy.positions.size() << " | " << status << "\n";
      }
  }
  EXPECT_GT(brute_forced, kMinBruteForced);
  EXPECT_GT(total, 80);
}

// The refined ranking on every toy game: regions and moves per state equal brute force
// over the memoryless strategies, and the checker certifies the strategy.
TEST(AdmissibleGames, ToyGamesRefinedMatchBruteForce) {
  int brute_forced = 0;
  const char* region_names[] = {"winning", "safe", "hopeful", "losing"};
  for (const auto& entry : fs::directory_iterator(kDir)) {
    if (entry.path().extension() != ".json") continue;
    const game::TurnGame g = read_game_file(entry.path().string());
    synth::AdmissibleOptions o;
    o.ranking = synth::AdmissibleRanking::refined;
    const auto r = synth::solve_admissible(g, o);
    const auto check = synth::check_refined(g, r.strategy);
    EXPECT_TRUE(check.ok) << entry.path() << ": " << check.message;
    std::string regions;
    for (std::uint32_t v = 0; v < g.num_states(); ++v)
      if (g.eve[v] && !g.target(v))
        regions += " " + g.names[v] + ":" + region_names[int(r.regions[v])];
    std::string status = "engine and checker (a zero-cost robot cycle: no brute force)";
    if (synth::testing::robot_cycles_positive(g)) {
      const auto brute = synth::testing::refined_brute(g, 100000);
      ASSERT_TRUE(brute) << entry.path();
      std::vector<std::set<std::uint32_t>> engine(g.num_states());
      std::vector<std::uint8_t> reached(g.num_states(), 0);
      for (std::size_t i = 0; i < r.strategy.positions.size(); ++i) {
        const auto v = r.strategy.positions[i].state;
        reached[v] = 1;
        if (!g.eve[v]) continue;
        for (const auto& m : r.strategy.moves[i]) engine[v].insert(m.edge);
      }
      for (std::uint32_t v = 0; v < g.num_states(); ++v) {
        EXPECT_EQ(int(r.regions[v]), brute->region[v]) << entry.path() << " " << g.names[v];
        if (!reached[v] || !g.eve[v] || g.target(v)) continue;
        EXPECT_EQ(engine[v], brute->moves[v]) << entry.path() << " " << g.names[v];
      }
      status = "brute force agrees";
      ++brute_forced;
    }
    std::cout << "[toy refined] " << entry.path().stem().string() << ": "
              << by_state_text(g, r.strategy) << " | regions" << regions << " | " << status << "\n";
  }
  EXPECT_GE(brute_forced, 5);
}

}  // namespace
}  // namespace quasar::io
