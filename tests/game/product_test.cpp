// Product of the explicit game with a DFA (REFERENCE-SEMANTICS.md §4.2) and atomic
// proposition resolution.
#include <gtest/gtest.h>

#include <deque>
#include <map>

#include "common/error.hpp"
#include "dd/dd.hpp"
#include "franka_fixture.hpp"
#include "game/explicit_game.hpp"
#include "game/load.hpp"
#include "game/turn_game.hpp"
#include "ltlf/dfa.hpp"
#include "ltlf/translate.hpp"

namespace quasar::game {
namespace {

const std::string kPddl = std::string(QUASAR_SHARED_DIR) + "/reference/pddl/";
const std::string kDomain = std::string(QUASAR_SOURCE_DIR) + "/domains/franka-hri.pddl";

// Independent reference: BFS over (s, z) pairs with std::map, counting states, edges and
// accepting states, and checking every product edge of `prod` against the definition.
void check_product(const ExplicitGame& game, const DfaView& dfa, const ProductGame& prod) {
  const GameGraph& g = game.graph;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> seen;
  std::deque<std::pair<std::uint32_t, std::uint32_t>> queue;
  auto step = [&](std::uint32_t z, std::uint32_t s) {
    std::vector<bool> l = label_of(game, s, dfa.props);
    std::unique_ptr<bool[]> b(new bool[l.size() + 1]);
    for (std::size_t i = 0; i < l.size(); ++i) b[i] = l[i];
    return dfa.step(z, std::span<const bool>(b.get(), l.size()));
  };
  std::uint64_t edges = 0, accepting = 0;
  seen[{g.initial, dfa.initial}] = 0;
  queue.push_back({g.initial, dfa.initial});
  while (!queue.empty()) {
    auto [s, z] = queue.front();
    queue.pop_front();
    if (dfa.accepting[z]) {
      ++accepting;
      continue;
    }
    for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
      for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
        ++edges;
        std::pair<std::uint32_t, std::uint32_t> t{g.resp_target[r], step(z, g.resp_target[r])};
        if (seen.emplace(t, static_cast<std::uint32_t>(seen.size())).second) queue.push_back(t);
      }
  }
  EXPECT_EQ(prod.graph.num_states(), seen.size());
  EXPECT_EQ(prod.graph.num_edges(), edges);
  EXPECT_EQ(prod.num_accepting(), accepting);
  const GameGraph& pg = prod.graph;
  ASSERT_EQ(prod.game_state[pg.initial], g.initial);
  ASSERT_EQ(prod.dfa_state[pg.initial], dfa.initial);
  for (std::uint32_t p = 0; p < pg.num_states(); ++p) {
    const std::uint32_t s = prod.game_state[p], z = prod.dfa_state[p];
    EXPECT_EQ(prod.accepting[p], dfa.accepting[z]);
    if (prod.accepting[p]) {
      EXPECT_EQ(pg.choice_begin[p], pg.choice_begin[p + 1]);  // terminal
      continue;
    }
    ASSERT_EQ(pg.choice_begin[p + 1] - pg.choice_begin[p],
              g.choice_begin[s + 1] - g.choice_begin[s]);
    for (std::uint32_t i = 0; i < pg.choice_begin[p + 1] - pg.choice_begin[p]; ++i) {
      const std::uint32_t pc = pg.choice_begin[p] + i, gc = g.choice_begin[s] + i;
      EXPECT_EQ(pg.choice_op[pc], g.choice_op[gc]);
      EXPECT_EQ(pg.choice_cost[pc], g.choice_cost[gc]);
      ASSERT_EQ(pg.resp_begin[pc + 1] - pg.resp_begin[pc], g.resp_begin[gc + 1] - g.resp_begin[gc]);
      for (std::uint32_t k = 0; k < pg.resp_begin[pc + 1] - pg.resp_begin[pc]; ++k) {
        const std::uint32_t pt = pg.resp_target[pg.resp_begin[pc] + k];
        const std::uint32_t gt = g.resp_target[g.resp_begin[gc] + k];
        EXPECT_EQ(pg.resp_op[pg.resp_begin[pc] + k], g.resp_op[g.resp_begin[gc] + k]);
        EXPECT_EQ(prod.game_state[pt], gt);
        EXPECT_EQ(prod.dfa_state[pt], step(z, gt));
      }
    }
  }
}

// F(p): two states, 1 accepting and absorbing.
DfaView eventually(const Proposition& p) {
  DfaView v;
  v.num_states = 2;
  v.initial = 0;
  v.accepting = {0, 1};
  v.props = {p};
  v.step = [](std::uint32_t z, std::span<const bool> l) -> std::uint32_t {
    return z == 1 || l[0] ? 1 : 0;
  };
  return v;
}

TEST(Product, HandMadeDfaAndInitialLabelNotRead) {
  // problem_1 of the regret tests: b0 starts at l0, so on(b0,l0) holds initially; the
  // product's initial state must still be non-accepting (§4.2, §9.1).
  Arena a = make_arena(testing::franka_task(testing::regret_problem_1(), 3));
  ExplicitGame g = explore(a);
  EXPECT_EQ(g.graph.num_edges(), 276u);
  Proposition p00 = resolve_proposition(a.task, "p00", reference_aliases(a.task));
  EXPECT_TRUE(holds(p00, std::span<const std::uint32_t>(g.state_values.data(), g.num_vars)));
  DfaView dfa = eventually(p00);
  ProductGame prod = build_product(g, dfa);
  EXPECT_EQ(prod.accepting[prod.graph.initial], 0);
  EXPECT_GT(prod.num_accepting(), 0u);
  check_product(g, dfa, prod);
}

TEST(Product, LtlfFormulasOnReferenceProblems) {
  struct Case {
    const char* problem;
    const char* formula;
  };
  const std::vector<Case> cases = {
      {"tests/test_quantitative_games/problem.pddl", "F(p00 & p11)"},
      {"tests/test_quantitative_games/problem.pddl", "F(p01 & XF(p17))"},
      {"tests/test_quantitative_games/problem.pddl", "F(p11 & p06 & F(p07 & F(p06)))"},
      {"tests/test_quantitative_games/problem.pddl", "F(p01 | p11)"},
      {"tests/test_regret_synthesis/problem.pddl", "F(p01) | F(p17)"},
      {"iros23/varying_locs/p00.pddl", "F(p01 & p22)"},
      {"tests/test_quantitative_games/problem.pddl", "F(\"on(b0,l1)\") & G(!\"on(b1, l6)\")"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(c.problem) + "  " + c.formula);
    Arena a = load_arena(kDomain, kPddl + c.problem);
    ExplicitGame g = explore(a);
    dd::Manager mgr;
    ltlf::Dfa dfa = ltlf::translate(c.formula, mgr);
    DfaView view = dfa_view(dfa, a.task, reference_aliases(a.task));
    ProductGame prod = build_product(g, view);
    EXPECT_LE(prod.graph.num_states(), std::uint64_t(g.graph.num_states()) * dfa.num_states());
    check_product(g, view, prod);
    ExploreOptions hashed;  // the hash-indexed path gives the same product
    hashed.dense_product_limit = 0;
    ProductGame prod2 = build_product(g, view, hashed);
    EXPECT_EQ(prod2.graph.resp_target, prod.graph.resp_target);
    EXPECT_EQ(prod2.game_state, prod.game_state);
    EXPECT_EQ(prod2.dfa_state, prod.dfa_state);
  }
}

// product_turn_game writes the CSR arrays directly; it must equal the game built from the
// edge list (a human state per choice with several responses, after the product states).
TEST(Product, TurnGameEqualsTheEdgeListConstruction) {
  for (const char* problem :
       {"tests/test_quantitative_games/problem.pddl", "iros23/varying_locs/p00.pddl"}) {
    Arena a = load_arena(kDomain, kPddl + problem);
    ExplicitGame g = explore(a);
    dd::Manager mgr;
    ltlf::Dfa dfa = ltlf::translate("F(p01 & XF(p17))", mgr);
    const ProductGame prod = build_product(g, dfa_view(dfa, a.task, reference_aliases(a.task)));
    const GameGraph& pg = prod.graph;
    std::vector<std::string> names;
    std::vector<std::uint8_t> eve(pg.num_states(), 1), acc(pg.num_states(), 0);
    for (std::uint32_t p = 0; p < pg.num_states(); ++p) {
      names.push_back("p" + std::to_string(p));
      acc[p] = prod.accepting[p];
    }
    std::vector<TurnEdge> edges;
    for (std::uint32_t p = 0; p < pg.num_states(); ++p) {
      if (acc[p]) continue;
      for (std::uint32_t c = pg.choice_begin[p]; c < pg.choice_begin[p + 1]; ++c) {
        if (pg.resp_begin[c + 1] - pg.resp_begin[c] == 1) {
          edges.push_back({p, pg.resp_target[pg.resp_begin[c]], pg.choice_cost[c]});
          continue;
        }
        const auto h = std::uint32_t(names.size());
        names.push_back(names[p] + "c" + std::to_string(c));
        eve.push_back(0);
        acc.push_back(0);
        edges.push_back({p, h, pg.choice_cost[c]});
        for (std::uint32_t r = pg.resp_begin[c]; r < pg.resp_begin[c + 1]; ++r)
          edges.push_back({h, pg.resp_target[r], 0});
      }
    }
    const TurnGame want = make_turn_game(names, eve, acc, pg.initial, edges);
    const TurnGame got = product_turn_game(prod);
    EXPECT_GT(got.num_states(), pg.num_states());
    EXPECT_EQ(got.names, want.names);
    EXPECT_EQ(got.eve, want.eve);
    EXPECT_EQ(got.accepting, want.accepting);
    EXPECT_EQ(got.initial, want.initial);
    EXPECT_EQ(got.edge_begin, want.edge_begin);
    EXPECT_EQ(got.edge_dst, want.edge_dst);
    EXPECT_EQ(got.edge_weight, want.edge_weight);
  }
}

TEST(Propositions, ResolutionAndErrors) {
  Arena a = load_arena(kDomain, kPddl + "tests/test_quantitative_games/problem.pddl");
  const pddl::Task& t = a.task;
  Proposition x = resolve_proposition(t, "on(b0,l1)");
  Proposition y = resolve_proposition(t, "(ON b0  l1)");
  Proposition z = resolve_proposition(t, "on(b0, l1)");
  EXPECT_EQ(x.var, y.var);
  EXPECT_EQ(x.value, y.value);
  EXPECT_EQ(x.var, z.var);
  EXPECT_EQ(x.value, z.value);
  EXPECT_EQ(t.variables[x.var].values[x.value], "on(b0,l1)");
  AliasTable al;
  al[parse_alias("goal=on(b1,l6)").first] = "on(b1,l6)";
  Proposition g = resolve_proposition(t, "goal", al);
  EXPECT_EQ(t.variables[g.var].values[g.value], "on(b1,l6)");
  EXPECT_EQ(g.name, "goal");
  AliasTable pij = reference_aliases(t);
  EXPECT_EQ(pij.at("p17"), "on(b1,l7)");
  EXPECT_EQ(pij.count("p0e"), 0u);
  EXPECT_EQ(pij.size(), 2u * 4u);  // 2 boxes x 4 numbered locations
  try {
    resolve_proposition(t, "on(b0,l9)", pij);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_NE(std::string(e.what()).find("on(b0,l0)"), std::string::npos) << e.what();
  }
  try {
    resolve_proposition(t, "p09", pij);  // no location l9: suggest the aliases/atoms near it
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("p0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_alias("novalue="), Error);
  EXPECT_THROW(parse_alias("=on(b0,l1)"), Error);
  // An unknown proposition inside a task formula surfaces from dfa_view.
  dd::Manager mgr;
  ltlf::Dfa dfa = ltlf::translate("F(q42)", mgr);
  EXPECT_THROW(dfa_view(dfa, t, pij), Error);
}

}  // namespace
}  // namespace quasar::game
