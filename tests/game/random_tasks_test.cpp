// Differential test of explore() against a direct interpreter of the turn models on random
// finite-domain tasks: random domain sizes (some states wider than 64 bits, so the packed
// keys span several words), positive/negative preconditions, conditional effects, every
// turn model, with and without a human bound.
#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "game/compact_game.hpp"
#include "game/explicit_game.hpp"
#include "game/load.hpp"

namespace quasar::game {
namespace {

using Values = std::vector<std::uint32_t>;

bool holds(const std::vector<pddl::Literal>& lits, const Values& s) {
  for (const auto& l : lits)
    if ((s[l.var] == l.value) != l.positive) return false;
  return true;
}

Values apply_op(const pddl::Operator& op, const Values& s) {
  Values t = s;
  for (const auto& e : op.effects)
    if (holds(e.condition, s)) t[e.var] = e.value;
  return t;
}

using Edge = std::tuple<Values, std::uint32_t, std::uint32_t, Values>;  // s, robot op, human op, s'

// The definition of the turn models (arena.hpp), on value vectors with std::set.
std::pair<std::set<Values>, std::multiset<Edge>> interpret(const Arena& a) {
  const bool bounded = a.human_bound.has_value();
  const std::size_t kv = a.task.variables.size();
  Values init = a.initial_state();
  std::set<Values> seen{init};
  std::deque<Values> queue{init};
  std::multiset<Edge> edges;
  auto push = [&](const Values& v) {
    if (seen.insert(v).second) queue.push_back(v);
  };
  while (!queue.empty()) {
    Values s = queue.front();
    queue.pop_front();
    const bool may = !bounded || s[kv] > 0;
    for (std::uint32_t r : a.robot_ops) {
      const auto& op = a.task.operators[r];
      if (!holds(op.precondition, s)) continue;
      Values t = apply_op(op, s);
      edges.insert({s, r, kNoMove, t});
      push(t);
      if (!may) continue;
      for (std::uint32_t h : a.human_ops) {
        const auto& hop = a.task.operators[h];
        Values u;
        switch (a.turns) {
          case TurnModel::reactive:
            if (!holds(hop.precondition, s) || !holds(hop.precondition, t)) continue;
            u = apply_op(hop, t);
            break;
          case TurnModel::sequential:
            if (!holds(hop.precondition, t)) continue;
            u = apply_op(hop, t);
            break;
          case TurnModel::alternating:
            if (!holds(hop.precondition, s)) continue;
            u = apply_op(hop, s);
            break;
        }
        if (bounded) --u[kv];
        edges.insert({s, r, h, u});
        push(u);
      }
    }
  }
  return {seen, edges};
}

pddl::Task random_task(std::mt19937& rng, bool wide) {
  pddl::Task t;
  std::uniform_int_distribution<int> nvars(wide ? 14 : 2, wide ? 20 : 5);
  const int n = nvars(rng);
  for (int v = 0; v < n; ++v) {
    // Wide tasks: ~5-7 bits per variable, > 64 bits in all.
    std::uniform_int_distribution<int> dom(wide ? 20 : 2, wide ? 100 : 5);
    pddl::Variable var;
    var.name = "v" + std::to_string(v);
    int d = dom(rng);
    for (int k = 0; k < d; ++k) {
      var.values.push_back(var.name + "=" + std::to_string(k));
      var.atom.push_back(-1);
    }
    t.variables.push_back(var);
    t.initial.push_back(0);
  }
  auto lit = [&](bool allow_neg) {
    std::uniform_int_distribution<int> vd(0, n - 1);
    pddl::Literal l;
    l.var = static_cast<std::uint32_t>(vd(rng));
    // Values near 0 so that chains of operators stay reachable.
    std::uniform_int_distribution<int> val(
        0, std::min<int>(3, int(t.variables[l.var].values.size()) - 1));
    l.value = static_cast<std::uint32_t>(val(rng));
    l.positive = !allow_neg || std::bernoulli_distribution(0.7)(rng);
    return l;
  };
  std::uniform_int_distribution<int> nops(6, 16), npre(0, 2), neff(1, 2);
  const int m = nops(rng);
  for (int i = 0; i < m; ++i) {
    pddl::Operator op;
    op.name = (i % 3 == 2 ? "human-op" : "robot-op");
    op.args = {std::to_string(i)};
    for (int k = npre(rng); k > 0; --k) op.precondition.push_back(lit(true));
    for (int k = neff(rng); k > 0; --k) {
      pddl::Effect e;
      pddl::Literal target = lit(false);
      e.var = target.var;
      e.value = target.value;
      if (std::bernoulli_distribution(0.3)(rng)) e.condition.push_back(lit(true));
      op.effects.push_back(e);
    }
    op.cost = 1 + i % 3;
    t.operators.push_back(op);
  }
  return t;
}

TEST(RandomTasks, ExploreMatchesTheTurnModelDefinitions) {
  std::mt19937 rng(20231);
  int wide_cases = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const bool wide = trial % 3 == 0;
    pddl::Task task = random_task(rng, wide);
    for (TurnModel turns : {TurnModel::reactive, TurnModel::sequential, TurnModel::alternating})
      for (int bound : {-1, 0, 2}) {
        if (turns == TurnModel::alternating && bound < 0) continue;
        ArenaOptions o;
        o.turns = turns;
        if (bound >= 0) o.human_bound = static_cast<std::uint32_t>(bound);
        Arena a = make_arena(task, o);
        ExploreOptions eo;
        eo.max_states = 200000;
        ExplicitGame g = explore(a, eo);
        auto [states, edges] = interpret(a);
        SCOPED_TRACE("trial " + std::to_string(trial) + " " + turn_model_name(turns) + " bound " +
                     std::to_string(bound));
        ASSERT_EQ(g.graph.num_states(), states.size());
        ASSERT_EQ(g.graph.num_edges(), edges.size());
        std::multiset<Edge> got;
        auto values = [&](std::uint32_t s) {
          return Values(g.state_values.begin() + std::ptrdiff_t(s) * g.num_vars,
                        g.state_values.begin() + std::ptrdiff_t(s + 1) * g.num_vars);
        };
        const GameGraph& gg = g.graph;
        for (std::uint32_t s = 0; s < gg.num_states(); ++s)
          for (std::uint32_t c = gg.choice_begin[s]; c < gg.choice_begin[s + 1]; ++c) {
            EXPECT_EQ(gg.choice_cost[c], task.operators[gg.choice_op[c]].cost);
            for (std::uint32_t r = gg.resp_begin[c]; r < gg.resp_begin[c + 1]; ++r)
              got.insert({values(s), gg.choice_op[c], gg.resp_op[r], values(gg.resp_target[r])});
          }
        ASSERT_TRUE(got == edges);
        if (wide && g.graph.num_states() > 1) ++wide_cases;
      }
  }
  EXPECT_GT(wide_cases, 20);  // the multi-word keys were exercised on non-trivial games
}

// --threads: explore() and build_compact_game() number states as with one thread, so every
// array is the same for 1, 2 and 4 threads (random tasks of every turn model, and a
// reference world large enough for many blocks of the queue).
void expect_same_games(const Arena& a, const std::string& what) {
  SCOPED_TRACE(what);
  ExploreOptions one;
  one.max_states = 200000;
  const ExplicitGame g1 = explore(a, one);
  const CompactGame c1 = build_compact_game(a, one);
  for (unsigned threads : {2u, 4u}) {
    ExploreOptions eo = one;
    eo.threads = threads;
    const ExplicitGame g = explore(a, eo);
    EXPECT_EQ(g.state_values, g1.state_values) << threads;
    EXPECT_EQ(g.graph.choice_begin, g1.graph.choice_begin) << threads;
    EXPECT_EQ(g.graph.choice_op, g1.graph.choice_op) << threads;
    EXPECT_EQ(g.graph.choice_cost, g1.graph.choice_cost) << threads;
    EXPECT_EQ(g.graph.resp_begin, g1.graph.resp_begin) << threads;
    EXPECT_EQ(g.graph.resp_target, g1.graph.resp_target) << threads;
    EXPECT_EQ(g.graph.resp_op, g1.graph.resp_op) << threads;
    const CompactGame c = build_compact_game(a, eo);
    EXPECT_EQ(c.reachable, c1.reachable) << threads;
    EXPECT_EQ(c.state_values, c1.state_values) << threads;
    EXPECT_EQ(c.choice_begin, c1.choice_begin) << threads;
    EXPECT_EQ(c.choice_end, c1.choice_end) << threads;
    EXPECT_EQ(c.human_begin, c1.human_begin) << threads;
    EXPECT_EQ(c.human_end, c1.human_end) << threads;
    EXPECT_EQ(c.choice_op, c1.choice_op) << threads;
    EXPECT_EQ(c.target, c1.target) << threads;
    EXPECT_EQ(c.excl_begin, c1.excl_begin) << threads;
    EXPECT_EQ(c.excl_pos, c1.excl_pos) << threads;
    EXPECT_EQ(c.human_target, c1.human_target) << threads;
    EXPECT_EQ(c.human_op, c1.human_op) << threads;
    EXPECT_EQ(c.num_reachable, c1.num_reachable) << threads;
  }
}

TEST(RandomTasks, ThreadCountsGiveTheSameGames) {
  std::mt19937 rng(777);
  for (int trial = 0; trial < 40; ++trial) {
    pddl::Task task = random_task(rng, trial % 4 == 0);
    for (TurnModel turns : {TurnModel::reactive, TurnModel::sequential, TurnModel::alternating})
      for (int bound : {-1, 2}) {
        if (turns == TurnModel::alternating && bound < 0) continue;
        ArenaOptions o;
        o.turns = turns;
        if (bound >= 0) o.human_bound = static_cast<std::uint32_t>(bound);
        expect_same_games(make_arena(task, o), "trial " + std::to_string(trial) + " " +
                                                   turn_model_name(turns) + " bound " +
                                                   std::to_string(bound));
      }
  }
  // varying_locs/p00: 2287 states, so the queue runs through many blocks.
  const std::string dir = std::string(QUASAR_SOURCE_DIR);
  expect_same_games(load_arena(dir + "/domains/franka-hri.pddl",
                               dir + "/examples/iros23/varying_locs/p00.pddl", {}),
                    "varying_locs/p00");
}

}  // namespace
}  // namespace quasar::game
