// PRISM-games' explicit turn-based SMG files (.tra/.trew/.lab) as game input: the papers'
// toy games written in that layout solve exactly as their quasar-game/1 originals, and bad
// files are errors naming file:line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "io/game_file.hpp"
#include "synth/admissible.hpp"

namespace quasar::io {
namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(QUASAR_SHARED_DIR) + "/reference/admissible/";

/// Writes g as DIR/NAME.tra/.trew/.lab the way PRISM-games exports an SMG (a goal state
/// gets PRISM's self-loop); returns the .tra path.
std::string write_prism(const game::TurnGame& g, const std::string& name) {
  const fs::path stem = fs::temp_directory_path() / ("quasar-prism-" + name);
  std::ofstream tra(stem.string() + ".tra"), trew(stem.string() + ".trew"),
      lab(stem.string() + ".lab");
  std::size_t choices = 0;
  for (std::uint32_t s = 0; s < g.num_states(); ++s)
    choices += std::max<std::size_t>(1, g.edge_begin[s + 1] - g.edge_begin[s]);
  tra << "# Transitions (SMG)\n" << g.num_states() << ":2 " << choices << " " << choices << "\n";
  trew << "# Transition rewards\n" << g.num_states() << " " << choices << " 0\n";
  for (std::uint32_t s = 0; s < g.num_states(); ++s) {
    const int p = g.eve[s] ? 0 : 1;
    if (g.edge_begin[s] == g.edge_begin[s + 1]) tra << s << ":" << p << " 0 " << s << " 1\n";
    for (std::uint32_t e = g.edge_begin[s]; e < g.edge_begin[s + 1]; ++e) {
      tra << s << ":" << p << " " << (e - g.edge_begin[s]) << " " << g.edge_dst[e] << " 1 a" << e
          << "\n";
      if (g.edge_weight[e] != 0)
        trew << s << " " << (e - g.edge_begin[s]) << " " << g.edge_dst[e] << " " << g.edge_weight[e]
             << "\n";
    }
  }
  lab << "0=\"init\" 1=\"deadlock\" 2=\"goal\"\n";
  for (std::uint32_t s = 0; s < g.num_states(); ++s) {
    if (s != g.initial && !g.accepting[s]) continue;
    lab << s << ":" << (s == g.initial ? " 0" : "") << (g.accepting[s] ? " 2" : "") << "\n";
  }
  return stem.string() + ".tra";
}

TEST(GameFilePrism, ToyGamesSolveAsTheirJsonOriginals) {
  int games = 0;
  for (const auto& entry : fs::directory_iterator(kDir)) {
    if (entry.path().extension() != ".json") continue;
    const game::TurnGame g = read_game_file(entry.path().string());
    const std::string tra = write_prism(g, entry.path().stem().string());
    EXPECT_TRUE(is_game_file(tra));
    const game::TurnGame p = read_game_file(tra);
    ASSERT_EQ(p.num_states(), g.num_states());
    EXPECT_EQ(p.initial, g.initial);
    EXPECT_EQ(p.eve, g.eve);
    for (std::int64_t b : {4, 10, 14}) {
      synth::AdmissibleOptions o;
      o.budget = b;
      const auto rg = synth::solve_admissible(g, o), rp = synth::solve_admissible(p, o);
      EXPECT_EQ(rp.value, rg.value) << tra;
      EXPECT_EQ(rp.coop_value, rg.coop_value) << tra;
      EXPECT_EQ(synth::allowed_by_state(p, rp.strategy), synth::allowed_by_state(g, rg.strategy))
          << tra << " B=" << b;
    }
    ++games;
  }
  EXPECT_EQ(games, 7);
}

void expect_error(const std::string& tra_text, const std::string& where, const std::string& what) {
  const fs::path stem = fs::temp_directory_path() / "quasar-prism-bad";
  std::ofstream(stem.string() + ".tra") << tra_text;
  std::ofstream(stem.string() + ".trew") << "2 2 0\n";
  std::ofstream(stem.string() + ".lab") << "0=\"init\" 1=\"goal\"\n0: 0\n1: 1\n";
  try {
    read_game_file(stem.string() + ".tra");
    ADD_FAILURE() << "no error for " << tra_text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(GameFilePrism, BadFilesNameFileAndLine) {
  expect_error("2:2 1 2\n0:0 0 1 0.5\n0:0 0 0 0.5\n", "quasar-prism-bad.tra:2", "probability");
  expect_error("2:3 1 1\n0:0 0 1 1\n", "quasar-prism-bad.tra:1", "2 players");
  expect_error("2 1 1\n0 0 1 1\n", "quasar-prism-bad.tra:1", "header");
  expect_error("2:2 1 1\n0:0 0 5 1\n", "quasar-prism-bad.tra:2", "out of range");
  expect_error("2:2 2 2\n0:0 0 1 1\n0:1 1 1 1\n", "quasar-prism-bad.tra:3", "owner");
}

}  // namespace
}  // namespace quasar::io
