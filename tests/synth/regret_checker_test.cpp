// The regret checker rejects wrong claims and bad strategies (so its acceptance in the
// other tests means something), and accepts the engines' strategies on the §8.2 vectors.
#include "synth/regret_checker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "regret_test_util.hpp"

namespace quasar::synth::regtest {
namespace {

using dd::kInf;
using dd::Value;

/// Delegates to a solution, but plays the lowest enabled operator everywhere.
class LowestOp : public RegretSolution {
 public:
  LowestOp(const RegretSolution& inner, const GameCase& s) : inner_(inner), s_(s) {}
  const RegretReport& report() const override { return inner_.report(); }
  Value value(std::span<const std::uint32_t> st, std::uint32_t z, Value u, Value b) const override {
    return inner_.value(st, z, u, b);
  }
  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> st, std::uint32_t z,
                                         Value u, Value b) const override {
    auto ops = inner_.optimal_ops(st, z, u, b);
    if (ops.empty()) return ops;
    // The lowest operator enabled in this game state.
    const auto& g = s_.game->graph;
    for (std::uint32_t x = 0; x < g.num_states(); ++x)
      if (std::equal(st.begin(), st.end(),
                     s_.game->state_values.begin() + std::ptrdiff_t(x) * s_.game->num_vars))
        return {g.choice_op[g.choice_begin[x]]};
    return ops;
  }
  Value best_alternative(std::span<const std::uint32_t> st, std::uint32_t z, Value u,
                         std::uint32_t op) const override {
    return inner_.best_alternative(st, z, u, op);
  }

 private:
  const RegretSolution& inner_;
  const GameCase& s_;
};

TEST(RegretChecker, AcceptsEnginesRejectsWrongClaimsAndBadStrategies) {
  auto s = franka_case(game::testing::regret_problem(), 2, "F(p01) | F(p17)");
  RegretOptions o;
  const CheckGame cg{*s->game, s->view};
  for (RegretAlgorithm alg : {RegretAlgorithm::reference, RegretAlgorithm::fast}) {
    o.algorithm = alg;
    auto sol = alg == RegretAlgorithm::reference ? solve_regret_explicit(input_of(*s), o)
                                                 : solve_regret_fast(input_of(*s), o);
    RegretCheckOptions co;
    co.all_optimal = true;
    const auto ok = check_regret_strategy(cg, 10, 7, *sol, co);
    EXPECT_TRUE(ok.ok) << ok.message;
    EXPECT_TRUE(ok.optimality_certified);
    EXPECT_EQ(ok.achieved, 7);
    EXPECT_LE(ok.worst_utility, 10);
    const auto low = check_regret_strategy(cg, 10, 6, *sol);
    EXPECT_FALSE(low.ok);  // the strategy achieves 7, not 6
    const auto high = check_regret_strategy(cg, 10, 8, *sol);
    EXPECT_FALSE(high.ok);
    LowestOp bad(*sol, *s);
    const auto b = check_regret_strategy(cg, 10, 7, bad);
    EXPECT_FALSE(b.ok) << b.message;
    // A budget below what the strategy needs is caught on replay.
    const auto tight = check_regret_strategy(cg, 8, 7, *sol, co);
    EXPECT_FALSE(tight.ok);
  }
  EXPECT_EQ(brute_force_regret(cg, 10, 50'000'000), std::optional<Value>(7));
}

/// Follows `inner` except at one G^br state, where it plays `op` and reports `value` there
/// (so its values stay consistent with its choice).
class DeviateOnce : public RegretSolution {
 public:
  struct At {
    std::vector<std::uint32_t> st;
    std::uint32_t z;
    Value u, b;
    bool operator==(const At&) const = default;
  };
  DeviateOnce(const RegretSolution& inner, At at, std::uint32_t op, Value value)
      : inner_(inner), at_(std::move(at)), op_(op), value_(value) {}
  const RegretReport& report() const override { return inner_.report(); }
  Value value(std::span<const std::uint32_t> st, std::uint32_t z, Value u, Value b) const override {
    return here(st, z, u, b) ? value_ : inner_.value(st, z, u, b);
  }
  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> st, std::uint32_t z,
                                         Value u, Value b) const override {
    return here(st, z, u, b) ? std::vector<std::uint32_t>{op_} : inner_.optimal_ops(st, z, u, b);
  }
  Value best_alternative(std::span<const std::uint32_t> st, std::uint32_t z, Value u,
                         std::uint32_t op) const override {
    return inner_.best_alternative(st, z, u, op);
  }

 private:
  bool here(std::span<const std::uint32_t> st, std::uint32_t z, Value u, Value b) const {
    return At{{st.begin(), st.end()}, z, u, b} == at_;
  }
  const RegretSolution& inner_;
  At at_;
  std::uint32_t op_;
  Value value_;
};

// The near miss of the mutation audit: a strategy that deviates at ONE state of its outcome
// to an action whose regret is exactly the claimed value + 1, with values consistent with
// that choice, must be rejected for the claim (and accepted for claim + 1, so the replay
// really computes +1, not some other number).
TEST(RegretChecker, RejectsADeviationAtOneStateWithRegretOneAboveTheClaim) {
  auto s = franka_case(game::testing::regret_problem(), 2, "F(p01) | F(p17)");
  const CheckGame cg{*s->game, s->view};
  RegretOptions o;
  const auto sol = solve_regret_explicit(input_of(*s), o);
  const Value budget = 10, claimed = 7;
  const auto& g = s->game->graph;
  const auto& view = s->view;
  // (x, z, u, b) successors of choice c: per response, the G^br state it leads to.
  auto successors = [&](std::uint32_t c, std::uint32_t z, Value u, Value b, Value ba) {
    std::vector<std::pair<std::uint32_t, DeviateOnce::At>> out;
    for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
      const std::uint32_t t = g.resp_target[r];
      const std::vector<bool> label = game::label_of(*s->game, t, view.props);
      std::unique_ptr<bool[]> letter(new bool[label.size() + 1]);
      std::copy(label.begin(), label.end(), letter.get());
      const std::uint32_t z2 = view.step(z, std::span<const bool>(letter.get(), label.size()));
      out.push_back(
          {t, {symtest::state_of(*s->game, t), z2, u + g.choice_cost[c], std::min(b, ba)}});
    }
    return out;
  };
  // Walk the strategy's outcome breadth-first; at each state try every other action.
  struct Node {
    std::uint32_t x;
    DeviateOnce::At at;
  };
  std::vector<Node> todo{{g.initial, {initial_state(*s), view.initial, 0, kInf}}};
  std::optional<std::pair<DeviateOnce::At, std::uint32_t>> found;
  for (std::size_t i = 0; i < todo.size() && !found && i < 10000; ++i) {
    const Node n = todo[i];
    const auto& at = n.at;
    const auto ops = sol->optimal_ops(at.st, at.z, at.u, at.b);
    if (ops.empty()) continue;
    for (std::uint32_t c = g.choice_begin[n.x]; c < g.choice_begin[n.x + 1]; ++c) {
      if (at.u + g.choice_cost[c] > budget) continue;
      const Value ba = sol->best_alternative(at.st, at.z, at.u, g.choice_op[c]);
      Value worst = 0;
      for (const auto& [t, next] : successors(c, at.z, at.u, at.b, ba))
        worst = std::max(worst, sol->value(next.st, next.z, next.u, next.b));
      if (g.choice_op[c] == ops[0]) {
        // The successor computation agrees with the engine's own choice.
        ASSERT_EQ(worst, sol->value(at.st, at.z, at.u, at.b));
        for (const auto& [t, next] : successors(c, at.z, at.u, at.b, ba)) todo.push_back({t, next});
      } else if (worst == claimed + 1 && !found) {
        found = {{at, g.choice_op[c]}};
      }
    }
  }
  ASSERT_TRUE(found) << "no action with regret claimed + 1 on the outcome";
  const DeviateOnce dev(*sol, found->first, found->second, claimed + 1);
  RegretCheckOptions co;
  co.certify_optimal = false;
  const auto near = check_regret_strategy(cg, budget, claimed, dev, co);
  EXPECT_FALSE(near.ok) << near.message;
  EXPECT_EQ(near.achieved, claimed + 1);
  const auto exact = check_regret_strategy(cg, budget, claimed + 1, dev, co);
  EXPECT_TRUE(exact.ok) << exact.message;
  // The engine's own strategy with the same claim passes (the deviation is what fails).
  EXPECT_TRUE(check_regret_strategy(cg, budget, claimed, *sol, co).ok);
}

TEST(RegretChecker, BruteForceIssue3) {
  auto s = franka_case(game::testing::regret_problem_1(), 3, "F(p01) | F(p17)");
  const CheckGame cg{*s->game, s->view};
  EXPECT_EQ(brute_force_regret(cg, 5), std::optional<Value>(1));
  EXPECT_EQ(brute_force_regret(cg, 3), std::optional<Value>(kInf));  // below min budget 4
  EXPECT_EQ(brute_force_regret(cg, 5, 3), std::nullopt);             // node limit
}

}  // namespace
}  // namespace quasar::synth::regtest
