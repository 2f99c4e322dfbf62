// Sizes that quasar produced itself (the reference states none for these worlds), each
// re-derived here by a second path: the symbolic engine's BDD reachability (no code shared
// with the explicit explorer) and a breadth-first product written in this test.
//
// Why the ARIA LAB demo has 90,369 game states but 90,242 (reachable) product states: the
// game is the world alone, every state expanded; the product pairs a game state with the
// task's DFA state and stops at accepting pairs (the task is done: REFERENCE-SEMANTICS.md
// §4, docs/semantics.md), so the game states reachable only through a state where the task
// holds are not in it. The test counts those (127 states) and the pairs (every game state
// of the product is in one DFA state only here, so 90,369 − 127 = 90,242).
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "game/explicit_game.hpp"
#include "game/symbolic_game.hpp"
#include "io/pipeline.hpp"
#include "io/scenario.hpp"
#include "tests/common/workload.hpp"

namespace {

using quasar::io::RunOptions;
using quasar::io::Scenario;
namespace game = quasar::game;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

/// The scenario's min-max run on the graph store (game and product materialized).
std::unique_ptr<quasar::io::RunResult> graph_run(const std::string& rel) {
  Scenario sc = quasar::io::load_scenario(example(rel));
  sc.objective = quasar::synth::Objective::minmax;
  sc.algorithm = quasar::io::Algorithm::dijkstra;
  sc.engine = quasar::synth::Engine::explicit_state;
  sc.explicit_store = quasar::settings::ExplicitStore::graph;
  RunOptions ro;
  ro.verify = false;
  return quasar::io::run_pipeline(sc, ro);
}

struct Product {
  std::uint64_t pairs = 0;        ///< reachable (game state, DFA state), accepting included
  std::uint64_t game_states = 0;  ///< distinct game states among them
};

/// The reachable product by its definition, on the explicit game graph: from (s0, z0), a
/// step to s' moves the DFA by the label of s'; accepting pairs are not expanded.
Product bfs_product(const quasar::io::RunResult& r) {
  const game::GameGraph& g = r.game->graph;
  const game::DfaView& d = r.dfa_view;
  const std::uint32_t nz = d.num_states;
  std::vector<std::uint8_t> seen(std::size_t(g.num_states()) * nz, 0), game_seen(g.num_states());
  std::deque<std::pair<std::uint32_t, std::uint32_t>> queue{{g.initial, d.initial}};
  seen[std::size_t(g.initial) * nz + d.initial] = 1;
  Product out;
  while (!queue.empty()) {
    const auto [s, z] = queue.front();
    queue.pop_front();
    ++out.pairs;
    if (!game_seen[s]) game_seen[s] = 1, ++out.game_states;
    if (d.accepting[z]) continue;
    for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
      for (std::uint32_t i = g.resp_begin[c]; i < g.resp_begin[c + 1]; ++i) {
        const std::uint32_t t = g.resp_target[i];
        const std::vector<bool> label = game::label_of(*r.game, t, d.props);
        std::vector<char> bytes(label.begin(), label.end());
        const std::unique_ptr<bool[]> lb(new bool[bytes.size() + 1]);
        for (std::size_t k = 0; k < bytes.size(); ++k) lb[k] = bytes[k] != 0;
        const std::uint32_t zt = d.step(z, {lb.get(), bytes.size()});
        std::uint8_t& mark = seen[std::size_t(t) * nz + zt];
        if (!mark) mark = 1, queue.emplace_back(t, zt);
      }
  }
  return out;
}

struct Sizes {
  std::uint64_t game_states, game_edges, product_states, product_game_states;
};

void check(const std::string& rel, const Sizes& want) {
  SCOPED_TRACE(rel);
  const auto r = graph_run(rel);
  ASSERT_TRUE(r->game && r->product);
  // The explicit explorer and product builder: the goldens.
  EXPECT_EQ(r->game->graph.num_states(), want.game_states);
  EXPECT_EQ(r->game->graph.num_edges(), want.game_edges);
  EXPECT_EQ(r->product->graph.num_states(), want.product_states);
  // The product again, by this test's breadth-first search.
  const Product p = bfs_product(*r);
  EXPECT_EQ(p.pairs, want.product_states);
  EXPECT_EQ(p.game_states, want.product_game_states);
  // The symbolic engine's reachability: the world alone, and the product.
  game::SymbolicGame sg(r->arena, r->dfa, r->dfa_view.props, game::TrMode::partitioned);
  EXPECT_EQ(sg.count_game_states(sg.game_reachable()), double(want.game_states));
  EXPECT_EQ(sg.num_product_states(), double(want.product_states));
  EXPECT_EQ(sg.num_game_states(), double(want.product_game_states));
}

// varying_locs/p02 (REFERENCE-SEMANTICS.md §8.3: "not measured"): 6,337 game states and
// 123,207 edges, the golden of ReferenceGames.ReactiveEdgeCounts (the hand-built fixture
// re-derives them too: ReferenceGames.VaryingLocsP02FixtureRederived); 6,282 product states,
// one per game state reached before the task is done.
TEST(Goldens, VaryingLocsP02GameAndProduct) {
  check("iros23/varying_locs/p02.json", {6337, 123207, 6282, 6282});
}

#if !QUASAR_TEST_SANITIZED
// The ARIA LAB demo (examples/aria-lab/demo.json): 90,369 game states and 496,507 edges
// (AriaDemo.GameSizeEqualsTheReferenceDemoBranch), 90,242 product states, of which 90,242
// distinct game states: 127 game states are reachable only after the task is done.
TEST(Goldens, AriaDemoGameAndProduct) {
  check("aria-lab/demo.json", {90369, 496507, 90242, 90242});
}
#endif

}  // namespace
