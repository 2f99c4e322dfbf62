// The stochastic human's objectives on hand-made games (values derived by hand in the
// comments) and on random games against brute force over every memoryless strategy.
#include "synth/stochastic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/rational.hpp"
#include "synth/stochastic_check.hpp"

namespace quasar::synth {
namespace {

// Operators: 0 "robot", 1 "human-a", 2 "human-b".
constexpr std::uint32_t kHa = 1, kHb = 2;

struct Resp {
  std::uint32_t op;  // game::kNoMove = pass
  std::uint32_t target;
};
struct Choice {
  std::int64_t cost;
  std::vector<Resp> resp;
};

struct World {
  game::Arena arena;
  game::ProductGame pg;
};

World make_world(const std::vector<std::vector<Choice>>& states, const std::vector<bool>& goal) {
  World w;
  for (const char* name : {"robot", "human-a", "human-b"}) {
    pddl::Operator op;
    op.name = name;
    w.arena.task.operators.push_back(op);
  }
  w.arena.robot_ops = {0};
  w.arena.human_ops = {1, 2};
  game::GameGraph& g = w.pg.graph;
  g.choice_begin.push_back(0);
  g.resp_begin.push_back(0);
  for (std::size_t s = 0; s < states.size(); ++s) {
    for (const Choice& c : states[s]) {
      g.choice_op.push_back(0);
      g.choice_cost.push_back(c.cost);
      for (const Resp& r : c.resp) {
        g.resp_target.push_back(r.target);
        g.resp_op.push_back(r.op);
      }
      g.resp_begin.push_back(std::uint32_t(g.resp_target.size()));
    }
    g.choice_begin.push_back(std::uint32_t(g.choice_op.size()));
    w.pg.game_state.push_back(std::uint32_t(s));
    w.pg.dfa_state.push_back(0);
    w.pg.accepting.push_back(goal[s] ? 1 : 0);
  }
  return w;
}

constexpr std::uint32_t kPass = game::kNoMove;

HumanDistribution human(Rational p, std::map<std::string, Rational> weights = {}) {
  HumanDistribution h;
  h.intervention = p;
  h.weights = std::move(weights);
  return h;
}

// State 0: A (cost 1): pass -> goal 1, human-a -> 0.  B (cost 3): pass -> goal.
World retry_world() {
  return make_world({{{1, {{kPass, 1}, {kHa, 0}}}, {3, {{kPass, 1}}}}, {}}, {false, true});
}

TEST(Rational, ExactArithmeticAndParsing) {
  EXPECT_EQ(Rational::parse("0.1", "P"), Rational(1, 10));
  EXPECT_EQ(Rational::parse("1/3", "P") + Rational(1, 6), Rational(1, 2));
  EXPECT_EQ(Rational::parse("-2.50", "P"), Rational(-5, 2));
  EXPECT_LT(Rational(1, 3), Rational(1, 2));
  EXPECT_GT(Rational(-1, 3), Rational(-1, 2));
  EXPECT_EQ(compare(Rational(7, 9), Rational(14, 18)), 0);
  EXPECT_THROW(Rational::parse("0.x", "P"), Error);
  EXPECT_THROW(Rational::parse("1/0", "P"), Error);
  EXPECT_THROW(Rational::parse("", "P"), Error);
  // Comparing never overflows, even when cross products would.
  const Rational::Int big = (Rational::Int(1) << 100) + 1;
  EXPECT_LT(Rational(big - 1, big), Rational(big, big + 1));
  // Beyond 128 bits the arithmetic goes on in big integers, exactly, and comes back.
  const Rational huge(Rational::Int(1) << 120, 1);
  const Rational square = huge * huge;
  EXPECT_TRUE(square.is_big());
  EXPECT_EQ(square / huge, huge);
  EXPECT_FALSE((square / huge).is_big());
  EXPECT_EQ((huge * Rational(256)).to_string(), "340282366920938463463374607431768211456");
  const Rational third = Rational(1) / (square * Rational(3));
  EXPECT_LT(third, Rational(1) / square);
  EXPECT_GT(third, Rational(0));
  EXPECT_EQ(third * square * Rational(3), Rational(1));
  EXPECT_EQ((square + Rational(1)) - square, Rational(1));
  EXPECT_EQ(-(square - square), Rational(0));
  EXPECT_LT(-square, Rational(-5));
  EXPECT_NEAR(square.to_double(), std::ldexp(1.0, 240), std::ldexp(1.0, 200));
  // Long division against 128-bit arithmetic on values near the limit.
  const Rational odd = square * Rational(3) + Rational(7), odd2 = odd * odd + Rational(12345);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const Rational::Int a = Rational::Int(rng() >> 1) << 60 | Rational::Int(rng() >> 4);
    const Rational::Int b = Rational::Int(rng() >> (i % 60)) + 1;
    const Rational x(a, b);
    EXPECT_EQ(x * square / square, x);
    EXPECT_EQ(x * odd / odd, x);
    EXPECT_EQ((x + odd2) * odd / odd - odd2, x);
    EXPECT_EQ(x / odd2 * odd2, x);
    EXPECT_EQ(x + square - square, x);
  }
  EXPECT_EQ(Rational(3, 4).to_string(), "3/4");
}

TEST(StochasticHand, RetryIsCheaperOnAverage) {
  World w = retry_world();
  // P = 1/2: E_A = 1 + E_A / 2 -> 2 < 3.
  StochasticMdp m = stochastic_mdp(w.pg, w.arena, human(Rational(1, 2)));
  ExpectedResult r = solve_expected(m);
  ASSERT_TRUE(r.initial_almost_sure);
  EXPECT_EQ(r.value(), Rational(2));
  EXPECT_EQ(r.strategy[0], 0u);
  StochasticCheck c = check_expected(w.pg, w.arena, human(Rational(1, 2)), r);
  EXPECT_TRUE(c.ok) << c.message;
  // P = 9/10: E_A = 1 / (1/10) = 10 > 3: B.
  m = stochastic_mdp(w.pg, w.arena, human(Rational(9, 10)));
  r = solve_expected(m);
  EXPECT_EQ(r.value(), Rational(3));
  EXPECT_EQ(r.strategy[0], 1u);
  // P = 1: A never finishes; B is the only almost-sure choice.
  m = stochastic_mdp(w.pg, w.arena, human(Rational(1)));
  r = solve_expected(m);
  EXPECT_EQ(r.value(), Rational(3));
  // P = 0: the human never moves: 1.
  m = stochastic_mdp(w.pg, w.arena, human(Rational(0)));
  EXPECT_EQ(solve_expected(m).value(), Rational(1));
}

TEST(StochasticHand, BudgetProbability) {
  World w = retry_world();
  const HumanDistribution h = human(Rational(1, 2));
  const StochasticMdp m = stochastic_mdp(w.pg, w.arena, h);
  // y(r) with r energy left: y(0) = 0, y(1) = 1/2, y(2) = 1/2 + y(1)/2 = 3/4,
  // y(3) = max(1/2 + y(2)/2, 1) = 1 (B).
  const Rational want[] = {Rational(0), Rational(1, 2), Rational(3, 4), Rational(1)};
  for (std::int64_t b = 0; b <= 3; ++b) {
    const BudgetResult r = solve_budget_probability(m, b);
    EXPECT_EQ(r.value(), want[b]) << "B = " << b;
    const StochasticCheck c = check_budget(w.pg, w.arena, h, r);
    EXPECT_TRUE(c.ok) << c.message;
  }
  // With 3 left the strategy takes B; with 2 left (after one A) it must take A.
  const BudgetResult r = solve_budget_probability(m, 3);
  EXPECT_EQ(r.strategy[r.index(0, 0)], 1u);
  EXPECT_EQ(r.strategy[r.index(0, 1)], 0u);
  EXPECT_THROW(solve_budget_probability(m, -1), Error);
}

TEST(StochasticHand, NoAlmostSureStrategyGivesTheBestProbability) {
  // 0: A (1): pass -> goal 1, human-a -> 2 (dead: loops). Best probability 1/2.
  World w =
      make_world({{{1, {{kPass, 1}, {kHa, 2}}}}, {}, {{1, {{kPass, 2}}}}}, {false, true, false});
  const HumanDistribution h = human(Rational(1, 2));
  const ExpectedResult r = solve_expected(stochastic_mdp(w.pg, w.arena, h));
  EXPECT_FALSE(r.initial_almost_sure);
  EXPECT_EQ(r.max_probability(), Rational(1, 2));
  const StochasticCheck c = check_expected(w.pg, w.arena, h, r);
  EXPECT_TRUE(c.ok) << c.message;
}

TEST(StochasticHand, WeightsPerActionSchema) {
  // 0: A (1): pass -> goal, human-a -> 0, human-b -> 2 (dead). P = 1/2, weights a 2, b 1:
  // x = 1/2 + (1/2)(2/3) x -> x = 3/4. No almost-sure strategy.
  World w = make_world({{{1, {{kPass, 1}, {kHa, 0}, {kHb, 2}}}}, {}, {{1, {{kPass, 2}}}}},
                       {false, true, false});
  HumanDistribution h = human(Rational(1, 2), {{"human-a", Rational(2)}});
  ExpectedResult r = solve_expected(stochastic_mdp(w.pg, w.arena, h));
  EXPECT_EQ(r.max_probability(), Rational(3, 4));
  EXPECT_TRUE(check_expected(w.pg, w.arena, h, r).ok);
  // Weight 0 on human-b: it never happens, so A finishes almost surely: E = 1 + E/2 = 2.
  h.weights["human-b"] = Rational(0);
  r = solve_expected(stochastic_mdp(w.pg, w.arena, h));
  ASSERT_TRUE(r.initial_almost_sure);
  EXPECT_EQ(r.value(), Rational(2));
  // Unknown schema, negative weight, P outside [0, 1]: errors naming the key.
  h.weights["human-c"] = Rational(1);
  EXPECT_THROW(h.validate(w.arena, "human_weights"), Error);
  h.weights.erase("human-c");
  h.weights["human-a"] = Rational(-1);
  EXPECT_THROW(h.validate(w.arena, "human_weights"), Error);
  EXPECT_THROW(human(Rational(3, 2)).validate(w.arena, "P"), Error);
}

TEST(StochasticHand, ZeroCostLoopIsNotAStrategy) {
  // 0: A (cost 0): pass -> 0 (a free loop that never finishes); B (cost 2): pass -> goal.
  // The least expected energy of a strategy that finishes is 2, not 0.
  World w = make_world({{{0, {{kPass, 0}}}, {2, {{kPass, 1}}}}, {}}, {false, true});
  const HumanDistribution h = human(Rational(1, 2));
  const StochasticMdp m = stochastic_mdp(w.pg, w.arena, h);
  const ExpectedResult r = solve_expected(m);
  EXPECT_EQ(r.value(), Rational(2));
  EXPECT_TRUE(check_expected(w.pg, w.arena, h, r).ok);
  EXPECT_THROW(solve_budget_probability(m, 3), Error);  // a zero-cost action
}

TEST(StochasticChecker, RejectsAWrongValueAndAStrategyThatDoesNotFinish) {
  World w = retry_world();
  const HumanDistribution h = human(Rational(1, 2));
  ExpectedResult r = solve_expected(stochastic_mdp(w.pg, w.arena, h));
  r.expected[0] = Rational(5, 2);
  EXPECT_FALSE(check_expected(w.pg, w.arena, h, r).ok);
  World loop = make_world({{{0, {{kPass, 0}}}, {2, {{kPass, 1}}}}, {}}, {false, true});
  ExpectedResult l = solve_expected(stochastic_mdp(loop.pg, loop.arena, h));
  l.strategy[0] = 0;  // the free loop
  const StochasticCheck c = check_expected(loop.pg, loop.arena, h, l);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.message.find("probability 1"), std::string::npos) << c.message;
  BudgetResult b = solve_budget_probability(stochastic_mdp(w.pg, w.arena, h), 2);
  b.probability[b.index(0, 0)] = Rational(1);
  EXPECT_FALSE(check_budget(w.pg, w.arena, h, b).ok);
}

// --- random games against brute force ---------------------------------------------------

World random_world(std::mt19937& rng, std::int64_t min_cost) {
  std::uniform_int_distribution<int> nstates(3, 6), nchoices(1, 3), cost(int(min_cost), 3),
      nhuman(0, 2);
  const int n = nstates(rng);
  std::uniform_int_distribution<int> target(0, n - 1);
  std::vector<std::vector<Choice>> states(static_cast<std::size_t>(n));
  std::vector<bool> goal(std::size_t(n), false);
  goal[std::size_t(n - 1)] = true;
  for (int s = 0; s + 1 < n; ++s) {
    const int k = nchoices(rng);
    for (int c = 0; c < k; ++c) {
      Choice ch{cost(rng), {{kPass, std::uint32_t(target(rng))}}};
      const int h = nhuman(rng);
      for (int i = 0; i < h; ++i)
        ch.resp.push_back({i == 0 ? kHa : kHb, std::uint32_t(target(rng))});
      states[std::size_t(s)].push_back(ch);
    }
  }
  return make_world(states, goal);
}

/// Every memoryless strategy's probability to finish and expected energy, by iterating
/// its chain in long double (no exact code shared with the engine).
struct Brute {
  long double best_expected = INFINITY;  // over strategies finishing almost surely
  long double best_probability = 0;
};

Brute brute_force(const StochasticMdp& m) {
  const std::uint32_t n = m.num_states();
  std::vector<std::uint32_t> sigma(n, kNoChoice), base(n, 0), count(n, 0);
  for (std::uint32_t s = 0; s < n; ++s) {
    base[s] = m.choice_begin[s];
    count[s] = m.choice_begin[s + 1] - m.choice_begin[s];
  }
  Brute b;
  std::vector<std::uint32_t> pick(n, 0);
  for (;;) {
    for (std::uint32_t s = 0; s < n; ++s) sigma[s] = count[s] ? base[s] + pick[s] : kNoChoice;
    std::vector<long double> prob(n, 0), cost(n, 0);
    for (int it = 0; it < 4000; ++it)
      for (std::uint32_t s = 0; s < n; ++s) {
        if (m.goal[s]) {
          prob[s] = 1;
          continue;
        }
        if (sigma[s] == kNoChoice) continue;
        long double p = 0, c = static_cast<long double>(m.choice_cost[sigma[s]]);
        for (std::uint32_t o = m.out_begin[sigma[s]]; o < m.out_begin[sigma[s] + 1]; ++o) {
          p += (long double)m.out_prob[o].to_double() * prob[m.out_target[o]];
          c += (long double)m.out_prob[o].to_double() * cost[m.out_target[o]];
        }
        prob[s] = p;
        cost[s] = c;
      }
    b.best_probability = std::max(b.best_probability, prob[m.initial]);
    if (prob[m.initial] > 1 - 1e-12L) b.best_expected = std::min(b.best_expected, cost[m.initial]);
    std::uint32_t s = 0;
    while (s < n && (count[s] == 0 || ++pick[s] == count[s])) {
      pick[s] = 0;
      ++s;
    }
    if (s == n) return b;
  }
}

TEST(StochasticRandom, EngineEqualsBruteForceAndChecker) {
  std::mt19937 rng(21);
  const Rational ps[] = {Rational(1, 10), Rational(1, 2), Rational(9, 10)};
  int almost_sure = 0, not_almost_sure = 0;
  for (int round = 0; round < 150; ++round) {
    const World w = random_world(rng, 1);
    const HumanDistribution h = human(ps[round % 3], {{"human-b", Rational(3)}});
    const StochasticMdp m = stochastic_mdp(w.pg, w.arena, h);
    const ExpectedResult r = solve_expected(m);
    const Brute b = brute_force(m);
    const StochasticCheck c = check_expected(w.pg, w.arena, h, r);
    EXPECT_TRUE(c.ok) << "round " << round << ": " << c.message;
    if (r.initial_almost_sure) {
      ++almost_sure;
      EXPECT_NEAR(double(b.best_expected), r.value().to_double(), 1e-6) << "round " << round;
    } else {
      ++not_almost_sure;
      EXPECT_FALSE(std::isfinite(double(b.best_expected))) << "round " << round;
      EXPECT_NEAR(double(b.best_probability), r.max_probability().to_double(), 1e-6)
          << "round " << round;
    }
    // The budget-bounded probability grows with B towards the best probability.
    Rational last(0);
    for (std::int64_t budget : {0, 2, 5, 9}) {
      const BudgetResult br = solve_budget_probability(m, budget);
      EXPECT_TRUE(check_budget(w.pg, w.arena, h, br).ok) << "round " << round;
      EXPECT_GE(br.value(), last);
      EXPECT_LE(br.value().to_double(), double(b.best_probability) + 1e-9);
      last = br.value();
    }
  }
  EXPECT_GT(almost_sure, 20);
  EXPECT_GT(not_almost_sure, 10);
}

TEST(StochasticRandom, ZeroCostsStillGiveTheOptimumOverFinishingStrategies) {
  std::mt19937 rng(7);
  for (int round = 0; round < 100; ++round) {
    const World w = random_world(rng, 0);
    const HumanDistribution h = human(Rational(1, 2));
    const StochasticMdp m = stochastic_mdp(w.pg, w.arena, h);
    const ExpectedResult r = solve_expected(m);
    EXPECT_TRUE(check_expected(w.pg, w.arena, h, r).ok) << "round " << round;
    if (r.initial_almost_sure) {
      EXPECT_NEAR(double(brute_force(m).best_expected), r.value().to_double(), 1e-6)
          << "round " << round;
    }
  }
}

}  // namespace
}  // namespace quasar::synth
