// The shared primitives of explicit games (explicit_game.hpp): state values, lookup by
// values, reverse edges and "label a state, step the DFA"; and common/checked.hpp's
// exact sum and value text.
#include "game/explicit_game.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "common/checked.hpp"
#include "common/error.hpp"

namespace quasar::game {
namespace {

// Three states with two variables: 0 = (0, 1), 1 = (2, 0), 2 = (0, 0).
// State 0: choice 0 -> {1, 2}, choice 1 -> {2}; state 1: choice 2 -> {0}; state 2: none.
ExplicitGame small_game() {
  ExplicitGame g;
  g.num_vars = 2;
  g.state_values = {0, 1, 2, 0, 0, 0};
  g.graph.choice_begin = {0, 2, 3, 3};
  g.graph.choice_op = {5, 6, 7};
  g.graph.choice_cost = {1, 2, 3};
  g.graph.resp_begin = {0, 2, 3, 4};
  g.graph.resp_target = {1, 2, 2, 0};
  g.graph.resp_op = {kNoMove, 9, kNoMove, 8};
  return g;
}

TEST(ExplicitGame, ValuesOfAState) {
  const ExplicitGame g = small_game();
  EXPECT_EQ(std::vector<std::uint32_t>(g.values(1).begin(), g.values(1).end()),
            (std::vector<std::uint32_t>{2, 0}));
  EXPECT_EQ(g.values(2).size(), 2u);
}

TEST(ExplicitGame, StateIndexFindsEveryStateAndNothingElse) {
  const ExplicitGame g = small_game();
  const StateIndex index(g);
  for (std::uint32_t s = 0; s < 3; ++s) EXPECT_EQ(index.find(g.values(s)), s);
  const std::vector<std::uint32_t> absent{1, 1}, short_key{0};
  EXPECT_EQ(index.find(absent), -1);
  EXPECT_EQ(index.find(short_key), -1);
}

TEST(ExplicitGame, ReverseEdgesListEveryResponseByTarget) {
  const ExplicitGame g = small_game();
  const ReverseEdges rv = reverse_edges(g.graph);
  EXPECT_EQ(rv.begin, (std::vector<std::uint32_t>{0, 1, 2, 4}));
  EXPECT_EQ(rv.resp, (std::vector<std::uint32_t>{3, 0, 1, 2}));
  EXPECT_EQ(rv.choice, (std::vector<std::uint32_t>{2, 0, 0, 1}));
  EXPECT_EQ(rv.choice_state, (std::vector<std::uint32_t>{0, 0, 1}));
  const auto into2 = rv.choices_into(2);
  EXPECT_EQ(std::vector<std::uint32_t>(into2.begin(), into2.end()),
            (std::vector<std::uint32_t>{0, 1}));
  // Restricted: only the human's moves (not the pass).
  const ReverseEdges human = reverse_edges(
      g.graph, [&](std::uint32_t, std::uint32_t r) { return g.graph.resp_op[r] != kNoMove; });
  EXPECT_EQ(human.begin, (std::vector<std::uint32_t>{0, 1, 1, 2}));
  EXPECT_EQ(human.resp, (std::vector<std::uint32_t>{3, 1}));
}

TEST(ExplicitGame, DfaStepperReadsTheLetterOfAState) {
  const ExplicitGame g = small_game();
  DfaView dfa;
  dfa.num_states = 2;
  dfa.accepting = {0, 1};
  dfa.props = {{"a", 0, 2}, {"b", 1, 1}};
  // Accept once "a" holds; the letter is recorded for the check below.
  std::vector<bool> seen;
  dfa.step = [&](std::uint32_t z, std::span<const bool> letter) {
    seen.assign(letter.begin(), letter.end());
    return letter[0] ? 1u : z;
  };
  const DfaStepper stepper(dfa, "test");
  EXPECT_EQ(stepper.step(0, g.values(0)), 0u);
  EXPECT_EQ(seen, (std::vector<bool>{false, true}));
  EXPECT_EQ(stepper.step(0, g.values(1)), 1u);
  EXPECT_EQ(seen, (std::vector<bool>{true, false}));
  const auto letter = stepper.letter(g.values(2));
  EXPECT_EQ(std::vector<bool>(letter.begin(), letter.end()), (std::vector<bool>{false, false}));
  EXPECT_EQ(label_of(g, 0, dfa.props), (std::vector<bool>{false, true}));

  DfaView empty;
  try {
    const DfaStepper broken(empty, "play");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    EXPECT_STREQ(e.what(), "play: incomplete DFA view");
  }
}

TEST(Checked, ExactSumAndValueText) {
  EXPECT_EQ(add_exact(2, 3, ErrorKind::input, "x"), 5);
  EXPECT_EQ(add_exact(kInfCost, 3, ErrorKind::input, "x"), kInfCost);
  EXPECT_EQ(add_exact(kInfCost - 2, 1, ErrorKind::input, "x"), kInfCost - 1);
  try {
    add_exact(kInfCost - 1, 1, ErrorKind::usage, "regret: value overflows 64-bit integers");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    EXPECT_STREQ(e.what(), "regret: value overflows 64-bit integers");
  }
  EXPECT_THROW(add_exact(kInfCost - 1, kInfCost - 1, ErrorKind::input, "x"), Error);
  EXPECT_EQ(value_text(kInfCost), "inf");
  EXPECT_EQ(value_text(0), "0");
  EXPECT_EQ(value_text(-3), "-3");
}

}  // namespace
}  // namespace quasar::game
