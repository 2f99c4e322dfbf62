// Explanations of lost games (io/explain.hpp, play/explain.hpp) checked against brute force:
// every field is recomputed here independently — winning and "alive" by naive fixed points
// over all (game state, DFA state) pairs, the largest human bound by re-solving the
// scenario with --human-bound K through the pipeline, the blockable conjuncts by solving
// each reduced formula — on the worlds in examples/explain and the lost reference games.
#include "io/explain.hpp"

#include <gtest/gtest.h>

#include <set>

#include "io/pipeline.hpp"

namespace {

using quasar::game::kNoMove;
namespace io = quasar::io;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

std::unique_ptr<io::RunResult> solve(io::Scenario sc) {
  io::RunOptions ro;
  ro.verify = false;
  ro.need_explicit_game = true;
  return io::run_pipeline(sc, ro);
}

bool winnable(io::Scenario sc) {
  io::RunOptions ro;
  ro.verify = false;
  ro.need_explicit_game = false;
  sc.objective = quasar::synth::Objective::minmax;
  return io::run_pipeline(sc, ro)->winning();
}

/// Naive fixed points over every (s, z) pair: the min-max winning pairs (`pass_only`:
/// against a human who always passes).
class BruteForce {
 public:
  explicit BruteForce(const io::RunResult& r) : r_(r) {
    const auto& g = r.game->graph;
    nz_ = r.dfa_view.num_states;
    next_z_.resize(std::size_t(g.num_states()) * nz_);
    for (std::uint32_t t = 0; t < g.num_states(); ++t) {
      const std::vector<bool> lab = quasar::game::label_of(*r.game, t, r.dfa_view.props);
      const std::unique_ptr<bool[]> l(new bool[lab.size() + 1]);
      for (std::size_t i = 0; i < lab.size(); ++i) l[i] = lab[i];
      for (std::uint32_t z = 0; z < nz_; ++z)
        next_z_[std::size_t(t) * nz_ + z] = r.dfa_view.step(z, {l.get(), lab.size()});
    }
    win_ = fixpoint(false);
    alive_ = fixpoint(true);
  }
  std::uint32_t step(std::uint32_t z, std::uint32_t t) const {
    return next_z_[std::size_t(t) * nz_ + z];
  }
  bool win(std::uint32_t s, std::uint32_t z) const { return win_[std::size_t(s) * nz_ + z]; }
  bool alive(std::uint32_t s, std::uint32_t z) const { return alive_[std::size_t(s) * nz_ + z]; }

 private:
  std::vector<bool> fixpoint(bool pass_only) const {
    const auto& g = r_.game->graph;
    std::vector<bool> w(std::size_t(g.num_states()) * nz_, false);
    for (std::uint32_t s = 0; s < g.num_states(); ++s)
      for (std::uint32_t z = 0; z < nz_; ++z)
        w[std::size_t(s) * nz_ + z] = r_.dfa_view.accepting[z];
    for (bool changed = true; changed;) {
      changed = false;
      for (std::uint32_t s = 0; s < g.num_states(); ++s)
        for (std::uint32_t z = 0; z < nz_; ++z) {
          if (w[std::size_t(s) * nz_ + z]) continue;
          for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c) {
            bool all = g.resp_begin[c] < g.resp_begin[c + 1], any_pass = false;
            for (std::uint32_t x = g.resp_begin[c]; x < g.resp_begin[c + 1]; ++x) {
              if (pass_only && g.resp_op[x] != kNoMove) continue;
              any_pass = true;
              const std::uint32_t t = g.resp_target[x];
              all = all && w[std::size_t(t) * nz_ + step(z, t)];
            }
            if (all && (any_pass || !pass_only)) {
              w[std::size_t(s) * nz_ + z] = true;
              changed = true;
              break;
            }
          }
        }
    }
    return w;
  }
  const io::RunResult& r_;
  std::uint32_t nz_ = 0;
  std::vector<std::uint32_t> next_z_;
  std::vector<bool> win_, alive_;
};

/// The pass response's target of robot operator `op` at game state s.
std::optional<std::uint32_t> pass_target(const io::RunResult& r, std::uint32_t s,
                                         std::uint32_t op) {
  const auto& g = r.game->graph;
  for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
    if (g.choice_op[c] == op && g.resp_begin[c] < g.resp_begin[c + 1] &&
        g.resp_op[g.resp_begin[c]] == kNoMove)
      return g.resp_target[g.resp_begin[c]];
  return std::nullopt;
}

bool is_response(const io::RunResult& r, std::uint32_t s, std::uint32_t op, std::uint32_t h,
                 std::uint32_t t) {
  const auto& g = r.game->graph;
  for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
    if (g.choice_op[c] == op)
      for (std::uint32_t x = g.resp_begin[c]; x < g.resp_begin[c + 1]; ++x)
        if (g.resp_op[x] == h && g.resp_target[x] == t) return true;
  return false;
}

/// Checks every field of the explanation of a lost scenario; returns it for the caller's
/// own expectations.
io::Explanation check_explanation(const io::Scenario& sc) {
  auto r = solve(sc);
  EXPECT_FALSE(r->winning());
  io::ExplainOptions eo;
  const io::Explanation e = io::explain_lost_game(*r, eo);
  const BruteForce bf(*r);
  const auto& w = e.witness;
  EXPECT_EQ(w.initial.game_state, r->game->graph.initial);
  EXPECT_EQ(w.initial.dfa_state, r->dfa_view.initial);
  EXPECT_FALSE(bf.win(w.initial.game_state, w.initial.dfa_state));
  // The witness is a play of the game that never leaves the losing states; the human moves
  // exactly when the pass would let the robot win (a move that matters), and the dead step
  // is the first position from which the robot cannot finish against a passing human.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> positions{
      {w.initial.game_state, w.initial.dfa_state}};
  std::vector<std::uint32_t> matters;
  std::optional<std::uint32_t> dead;
  if (!bf.alive(w.initial.game_state, w.initial.dfa_state)) dead = 0;
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    const auto& s = w.steps[i];
    EXPECT_EQ(s.before.game_state, positions.back().first);
    EXPECT_EQ(s.before.dfa_state, positions.back().second);
    EXPECT_TRUE(is_response(*r, s.before.game_state, s.robot_op, s.human_op, s.after.game_state));
    EXPECT_EQ(s.after.dfa_state, bf.step(s.before.dfa_state, s.after.game_state));
    EXPECT_FALSE(bf.win(s.after.game_state, s.after.dfa_state)) << "step " << i + 1;
    const auto pt = pass_target(*r, s.before.game_state, s.robot_op);
    EXPECT_TRUE(pt.has_value());
    if (!pt) break;
    const bool pass_wins = bf.win(*pt, bf.step(s.before.dfa_state, *pt));
    EXPECT_EQ(s.human_op != kNoMove, pass_wins) << "step " << i + 1;
    if (s.human_op != kNoMove && pass_wins) matters.push_back(std::uint32_t(i + 1));
    EXPECT_EQ(s.matters, s.human_op != kNoMove && pass_wins);
    EXPECT_EQ(s.dead_after, !bf.alive(s.after.game_state, s.after.dfa_state));
    if (!dead && s.dead_after) dead = std::uint32_t(i + 1);
    positions.emplace_back(s.after.game_state, s.after.dfa_state);
  }
  EXPECT_EQ(w.moves_that_matter, matters);
  EXPECT_EQ(w.dead_step, dead);
  if (w.end == "dead") {
    EXPECT_TRUE(dead.has_value());
    EXPECT_EQ(*dead, positions.size() - 1);  // the witness stops where the task dies
  } else if (w.end == "loop") {
    EXPECT_FALSE(dead.has_value());
    EXPECT_LT(w.loop_to, positions.size() - 1);
    EXPECT_EQ(positions[w.loop_to], positions.back());
    for (std::size_t i = 0; i + 1 < positions.size(); ++i)
      for (std::size_t j = i + 1; j + 1 < positions.size(); ++j)
        EXPECT_NE(positions[i], positions[j]);  // the first repetition ends it
  } else {
    ADD_FAILURE() << "unexpected end " << w.end;
  }
  // The largest bound, by re-solving with --human-bound K (up to 6, or the scenario's).
  const std::uint32_t top = sc.human_bound ? *sc.human_bound : 6;
  std::optional<std::uint32_t> largest;
  bool all = true;
  for (std::uint32_t k = 0; k <= top; ++k) {
    io::Scenario b = sc;
    b.human_bound = k;
    const bool won = winnable(b);
    if (won) {
      EXPECT_EQ(largest ? *largest + 1 : 0, k) << "realizability is monotone in K";
      largest = k;
    }
    all = all && won;
  }
  using Kind = quasar::play::BoundAnswer::Kind;
  if (!largest) {
    EXPECT_EQ(e.bound.kind, Kind::none);
  } else if (all) {
    EXPECT_EQ(e.bound.kind, Kind::every);
  } else {
    EXPECT_EQ(e.bound.kind, Kind::finite);
    EXPECT_EQ(e.bound.k, *largest);
  }
  // The blockable conjuncts, by solving the formula without each one.
  const auto parts = io::top_level_conjuncts(sc.task);
  std::set<std::string> blockable;
  if (parts.size() > 1)
    for (std::size_t i = 0; i < parts.size(); ++i) {
      std::string rest;
      for (std::size_t j = 0; j < parts.size(); ++j)
        if (j != i) rest += (rest.empty() ? "(" : " & (") + parts[j] + ")";
      io::Scenario d = sc;
      d.task = rest;
      if (winnable(d)) blockable.insert(parts[i]);
    }
  EXPECT_TRUE(e.blockable.has_value());
  if (e.blockable) {
    EXPECT_EQ(std::set<std::string>(e.blockable->begin(), e.blockable->end()), blockable);
  }
  return e;
}

TEST(Explain, OrderedTaskTheHumanBlocksEarly) {
  const auto sc = io::load_scenario(example("explain/blocked-order.json"));
  const auto e = check_explanation(sc);
  EXPECT_EQ(e.witness.dead_step, 3u);
  EXPECT_EQ(e.witness.moves_that_matter, (std::vector<std::uint32_t>{2, 3}));
  // With any finite bound the robot clears b1 out of the human region first.
  EXPECT_EQ(e.bound.kind, quasar::play::BoundAnswer::Kind::every);
  EXPECT_TRUE(e.blockable->empty());
}

TEST(Explain, UnboundedHumanWinsByALoop) {
  const auto sc = io::load_scenario(example("explain/loop.json"));
  const auto e = check_explanation(sc);
  EXPECT_EQ(e.witness.end, "loop");
  EXPECT_FALSE(e.witness.dead_step.has_value());
  EXPECT_EQ(e.witness.moves_that_matter.size(), e.witness.steps.size());
  EXPECT_EQ(e.bound.kind, quasar::play::BoundAnswer::Kind::every);
}

TEST(Explain, OneBlockableConjunct) {
  const auto sc = io::load_scenario(example("explain/blockable.json"));
  const auto e = check_explanation(sc);
  EXPECT_EQ(e.witness.dead_step, 4u);
  EXPECT_EQ(e.witness.moves_that_matter, (std::vector<std::uint32_t>{4}));
  EXPECT_EQ(e.bound.kind, quasar::play::BoundAnswer::Kind::finite);
  EXPECT_EQ(e.bound.k, 0u);
  EXPECT_EQ(*e.blockable, (std::vector<std::string>{"G !p17"}));
}

TEST(Explain, BoundedLostGameAsksOnlySmallerBounds) {
  auto sc = io::load_scenario(example("explain/blockable.json"));
  sc.human_bound = 3;
  const auto e = check_explanation(sc);
  EXPECT_EQ(e.bound.kind, quasar::play::BoundAnswer::Kind::finite);
  EXPECT_EQ(e.bound.k, 0u);
}

TEST(Explain, LostReferenceGames) {
  for (const char* f : {"tests/games/minmax-1.json", "tests/games/minmax-3.json",
                        "tests/games/minmax-arch2.json"}) {
    SCOPED_TRACE(f);
    check_explanation(io::load_scenario(example(f)));
  }
}

TEST(Explain, WinningGameIsRefused) {
  auto r = solve(io::load_scenario(example("tests/games/minmax-4.json")));
  ASSERT_TRUE(r->winning());
  EXPECT_THROW(io::explain_lost_game(*r), quasar::Error);
}

TEST(Explain, JsonHasTheIssueKeys) {
  auto r = solve(io::load_scenario(example("explain/blockable.json")));
  const auto e = io::explain_lost_game(*r);
  const auto j = io::explanation_json(*r, e);
  std::set<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
  EXPECT_EQ(keys,
            (std::set<std::string>{"dead_step", "moves_that_matter", "largest_realizable_bound",
                                   "blockable_conjuncts", "witness"}));
  EXPECT_EQ(j["dead_step"], 4);
  EXPECT_EQ(j["largest_realizable_bound"], 0);
  EXPECT_EQ(j["witness"]["steps"].size(), 4u);
  EXPECT_EQ(j["witness"]["steps"][3]["after"]["dfa"], e.witness.steps[3].after.dfa_state);
  EXPECT_EQ(j["witness"]["steps"][3]["after"]["dead"], true);
  EXPECT_EQ(j["witness"]["steps"][3]["human"], "human-move(b1,l6,l7)");
  const auto p = io::witness_play_json(*r, e);
  EXPECT_EQ(p["format"], "quasar-play");
  EXPECT_EQ(p["steps"][3]["matters"], true);
  EXPECT_EQ(p["steps"][2]["matters"], false);
  EXPECT_EQ(p["explanation"]["dead_step"], 4);
}

}  // namespace
