// The symbolic regret engine (synth::solve_regret_symbolic, monolithic and partitioned) on
// the reference's regret vectors (REFERENCE-SEMANTICS.md §8.2, §8.3).
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "common/error.hpp"
#include "game/arena.hpp"
#include "game/explicit_game.hpp"
#include "game/load.hpp"
#include "ltlf/translate.hpp"
#include "pddl/pddl.hpp"
#include "random_franka.hpp"
#include "regret_test_util.hpp"
#include "synth/regret.hpp"
#include "synth/regret_checker.hpp"
#include "tests/common/workload.hpp"

namespace quasar::synth {
namespace {

constexpr int kRandomGames = quasar::test::workload(1100, 100);

using dd::kInf;
using dd::Value;

const std::string kSrc = QUASAR_SOURCE_DIR;

/// One regret problem: the franka domain on a problem file, a formula and a weight.
struct RegretCase {
  std::unique_ptr<dd::Manager> mgr = std::make_unique<dd::Manager>();
  game::Arena arena;
  ltlf::Dfa dfa;
  game::DfaView view;
  std::shared_ptr<game::ExplicitGame> game;

  RegretCase(const std::string& problem, const std::string& formula, double f,
             game::TurnModel turns = game::TurnModel::reactive,
             std::optional<std::uint32_t> bound = {}) {
    game::LoadOptions lo;
    lo.weight = f;
    lo.arena.turns = turns;
    lo.arena.human_bound = bound;
    const std::string domain = turns == game::TurnModel::alternating
                                   ? "/domains/franka-hri-alternating.pddl"
                                   : "/domains/franka-hri.pddl";
    arena = game::load_arena(kSrc + domain, kSrc + "/" + problem, lo);
    dfa = ltlf::translate(formula, *mgr);
    view = game::dfa_view(dfa, arena.task, game::reference_aliases(arena.task));
    game = std::make_shared<game::ExplicitGame>(game::explore(arena));
  }
  RegretInput input() const { return RegretInput{arena, dfa, view, game}; }
  std::unique_ptr<RegretSolution> solve(TrMode tr, bool zero_code = false) const {
    RegretOptions o;
    o.engine = Engine::symbolic;
    o.tr = tr;
    o.utility_zero_code = zero_code;
    return solve_regret_symbolic(input(), o);
  }
  /// Names of the optimal operators at a G^br state.
  std::vector<std::string> optimal(const RegretSolution& s, const std::vector<std::uint32_t>& st,
                                   std::uint32_t z, Value u, Value b) const {
    std::vector<std::string> out;
    for (std::uint32_t op : s.optimal_ops(st, z, u, b))
      out.push_back(game::operator_name(arena.task.operators[op]));
    return out;
  }
};

std::vector<Value> range(Value a, Value b) {
  std::vector<Value> v;
  for (Value i = a; i <= b; ++i) v.push_back(i);
  return v;
}

bool has_prefix(const std::vector<std::string>& names, const std::string& p) {
  for (const auto& n : names)
    if (n.rfind(p, 0) == 0) return true;
  return false;
}

/// Walks G^br explicitly (the game graph, the oracle's best alternatives) and asserts that
/// the symbolic solution agrees with the oracle at every state: values, optimal operators and
/// best alternatives; plus the whole report. Returns the number of G^br states compared.
std::uint64_t expect_same_as_oracle(const RegretSolution& sym, const RegretSolution& ora,
                                    const game::ExplicitGame& game, const game::DfaView& view,
                                    std::uint64_t max_states = 200000) {
  const RegretReport& a = sym.report();
  const RegretReport& b = ora.report();
  EXPECT_EQ(a.min_budget, b.min_budget);
  EXPECT_EQ(a.budget, b.budget);
  EXPECT_EQ(a.coop_value, b.coop_value);
  EXPECT_EQ(a.regret, b.regret);
  EXPECT_EQ(a.best_alternatives, b.best_alternatives);
  EXPECT_EQ(a.iterations.minmax, b.iterations.minmax);
  EXPECT_EQ(a.iterations.coop, b.iterations.coop);
  EXPECT_EQ(a.iterations.regret, b.iterations.regret);
  EXPECT_EQ(a.graph_of_utility.has_value(), b.graph_of_utility.has_value());
  if (a.graph_of_utility && b.graph_of_utility) {
    for (int k = 0; k < 2; ++k) {
      const RegretGraphCounts& x = k ? *a.graph_of_best_response : *a.graph_of_utility;
      const RegretGraphCounts& y = k ? *b.graph_of_best_response : *b.graph_of_utility;
      SCOPED_TRACE(k ? "graph of best response" : "graph of utility");
      EXPECT_EQ(x.states, y.states);
      EXPECT_EQ(x.leaves, y.leaves);
      EXPECT_EQ(x.edges, y.edges);
      EXPECT_EQ(x.leaf_values, y.leaf_values);
      EXPECT_EQ(x.fp_layer, y.fp_layer);
    }
  }
  if (b.budget == kInf) return 0;
  const game::GameGraph& gg = game.graph;
  auto values = [&](std::uint32_t s) {
    return std::vector<std::uint32_t>(
        game.state_values.begin() + std::ptrdiff_t(s) * game.num_vars,
        game.state_values.begin() + std::ptrdiff_t(s + 1) * game.num_vars);
  };
  struct Node {
    std::uint32_t s, z;
    Value u, b;
    bool operator<(const Node& o) const {
      return std::tie(s, z, u, b) < std::tie(o.s, o.z, o.u, o.b);
    }
  };
  std::set<Node> seen;
  std::vector<Node> todo = {{gg.initial, view.initial, 0, kInf}};
  seen.insert(todo[0]);
  std::uint32_t bad = 0;
  std::unique_ptr<bool[]> label(new bool[view.props.size() + 1]);
  while (!todo.empty() && bad < 5 && seen.size() < max_states) {
    const Node n = todo.back();
    todo.pop_back();
    const auto st = values(n.s);
    if (sym.value(st, n.z, n.u, n.b) != ora.value(st, n.z, n.u, n.b) ||
        sym.optimal_ops(st, n.z, n.u, n.b) != ora.optimal_ops(st, n.z, n.u, n.b)) {
      ++bad;
      ADD_FAILURE() << "value or optimal operators differ at game state " << n.s << " z " << n.z
                    << " u " << n.u << " b " << n.b << ": " << sym.value(st, n.z, n.u, n.b)
                    << " vs " << ora.value(st, n.z, n.u, n.b);
    }
    if (view.accepting[n.z]) continue;
    for (std::uint32_t ch = gg.choice_begin[n.s]; ch < gg.choice_begin[n.s + 1]; ++ch) {
      const std::uint32_t op = gg.choice_op[ch];
      const Value ba = ora.best_alternative(st, n.z, n.u, op);
      if (sym.best_alternative(st, n.z, n.u, op) != ba) {
        ++bad;
        ADD_FAILURE() << "best alternative differs at game state " << n.s << " op " << op;
      }
      const Value u = n.u + gg.choice_cost[ch];
      if (u > b.budget) continue;
      for (std::uint32_t r = gg.resp_begin[ch]; r < gg.resp_begin[ch + 1]; ++r) {
        const std::uint32_t t = gg.resp_target[r];
        const auto tv = values(t);
        for (std::size_t i = 0; i < view.props.size(); ++i)
          label[i] = game::holds(view.props[i], tv);
        const Node next{t, view.step(n.z, std::span<const bool>(label.get(), view.props.size())), u,
                        std::min(n.b, ba)};
        if (seen.insert(next).second) todo.push_back(next);
      }
    }
  }
  return seen.size();
}

struct Expected {
  Value min_budget, budget, regret;
  RegretGraphCounts gu, gbr;
  std::uint32_t coop_iterations, regret_iterations;
  std::vector<Value> ba;
};

void expect_counts(const RegretGraphCounts& got, const RegretGraphCounts& want, bool edges) {
  EXPECT_EQ(got.states, want.states);
  EXPECT_EQ(got.leaves, want.leaves);
  if (edges) {
    EXPECT_EQ(got.edges, want.edges);
  }
  EXPECT_EQ(got.leaf_values, want.leaf_values);
  if (want.fp_layer) {
    EXPECT_EQ(got.fp_layer, want.fp_layer);
  }
}

void expect_report(const RegretReport& r, const Expected& x, bool gu_edges = true) {
  EXPECT_EQ(r.min_budget, x.min_budget);
  EXPECT_EQ(r.budget, x.budget);
  EXPECT_EQ(r.coop_value, 1);
  EXPECT_EQ(r.regret, x.regret);
  ASSERT_TRUE(r.graph_of_utility && r.graph_of_best_response);
  {
    SCOPED_TRACE("graph of utility");
    expect_counts(*r.graph_of_utility, x.gu, gu_edges);
  }
  {
    SCOPED_TRACE("graph of best response");
    expect_counts(*r.graph_of_best_response, x.gbr, true);
  }
  EXPECT_EQ(r.iterations.coop, x.coop_iterations);
  EXPECT_EQ(r.iterations.regret, x.regret_iterations);
  ASSERT_TRUE(r.best_alternatives);
  EXPECT_EQ(*r.best_alternatives, x.ba);
}

// §8.2, problem.pddl, f = 2 (the monolithic and the "one chance" tests).
const Expected kF2 = {
    8, 10, 7,           {284, 105, 1445, range(1, 10), 12}, {438, 168, 2223, range(0, 9), 12},
    4, 5,  range(1, 10)};

TEST(RegretSymbolic, ReferenceF2BothRelations) {
  RegretCase c("examples/tests/regret/problem.pddl", "F(p01) | F(p17)", 2);
  for (TrMode tr : {TrMode::monolithic, TrMode::partitioned}) {
    SCOPED_TRACE(tr == TrMode::monolithic ? "monolithic" : "partitioned");
    const auto s = c.solve(tr);
    expect_report(s->report(), kF2);
    const auto s0 = c.arena.initial_state();
    EXPECT_EQ(s->value(s0, c.dfa.initial(), 0, kInf), 7);
    const auto first = c.optimal(*s, s0, c.dfa.initial(), 0, kInf);
    EXPECT_TRUE(has_prefix(first, "transit(b1"));  // asserted by the reference
    EXPECT_TRUE(has_prefix(first, "transit(b0"));  // measured tie
  }
}

// §8.2 "two chance": f = 3, partitioned; the reference's symbolic coop count is 5 (§9.4).
TEST(RegretSymbolic, ReferenceF3TwoChance) {
  RegretCase c("examples/tests/regret/problem.pddl", "F(p01) | F(p17)", 3);
  const Expected x = {
      12, 15, 11,          {483, 167, 2623, range(1, 15), 18}, {1028, 368, 5625, range(0, 14), 18},
      4,  5,  range(1, 15)};
  const auto s = c.solve(TrMode::partitioned);
  expect_report(s->report(), x);
  const auto s0 = c.arena.initial_state();
  const std::uint32_t z0 = c.dfa.initial();
  EXPECT_TRUE(has_prefix(c.optimal(*s, s0, z0, 0, kInf), "transit(b1"));
  // After transit b1 answered by human-move b1 l6 -> l8, transit b1 is optimal again.
  const auto ops = s->optimal_ops(s0, z0, 0, kInf);
  bool checked = false;
  for (std::uint32_t op : ops) {
    const auto& o = c.arena.task.operators[op];
    if (game::operator_name(o).rfind("transit(b1", 0) != 0) continue;
    const Value ba = s->best_alternative(s0, z0, 0, op);
    // Successor: find the game state reached by op and the human's move of b1 to l8.
    const game::GameGraph& gg = c.game->graph;
    for (std::uint32_t ch = gg.choice_begin[gg.initial]; ch < gg.choice_begin[gg.initial + 1];
         ++ch) {
      if (gg.choice_op[ch] != op) continue;
      for (std::uint32_t r = gg.resp_begin[ch]; r < gg.resp_begin[ch + 1]; ++r) {
        if (gg.resp_op[r] == game::kNoMove) continue;
        const std::string h = game::operator_name(c.arena.task.operators[gg.resp_op[r]]);
        if (h.find("b1") == std::string::npos || h.find("l8") == std::string::npos) continue;
        const std::uint32_t t = gg.resp_target[r];
        std::vector<std::uint32_t> st(c.game->state_values.begin() + t * c.game->num_vars,
                                      c.game->state_values.begin() + (t + 1) * c.game->num_vars);
        std::vector<bool> label;
        for (const auto& p : c.view.props) label.push_back(st[p.var] == p.value);
        std::unique_ptr<bool[]> lb(new bool[label.size() + 1]);
        for (std::size_t i = 0; i < label.size(); ++i) lb[i] = label[i];
        const std::uint32_t z1 = c.view.step(z0, std::span<const bool>(lb.get(), label.size()));
        EXPECT_TRUE(has_prefix(c.optimal(*s, st, z1, o.cost, std::min(kInf, ba)), "transit(b1"));
        checked = true;
      }
    }
  }
  EXPECT_TRUE(checked);
  // §9.4 emulation: the reference's symbolic count; every value and count unchanged.
  const auto z = c.solve(TrMode::partitioned, true);
  EXPECT_EQ(z->report().iterations.coop, 5u);
  EXPECT_EQ(z->report().regret, 11);
  EXPECT_EQ(z->report().coop_value, 1);
}

// §8.2 issue 3: problem_1, f = 3, monolithic.
TEST(RegretSymbolic, ReferenceIssue3) {
  RegretCase c("examples/tests/regret/problem_1.pddl", "F(p01) | F(p17)", 3);
  const Expected x = {4, 5, 1,        {12, 4, 30, {1, 3, 4}, 8}, {12, 4, 30, {0, 1, 2}, 8},
                      4, 5, {1, 3, 4}};
  for (TrMode tr : {TrMode::monolithic, TrMode::partitioned}) {
    SCOPED_TRACE(tr == TrMode::monolithic ? "monolithic" : "partitioned");
    const auto s = c.solve(tr);
    expect_report(s->report(), x);
    // The reference's K and R blocks (its 21 total variables also count action codes).
    EXPECT_EQ(s->report().stats.extra.at("utility_bits"), 3u);
    EXPECT_EQ(s->report().stats.extra.at("best_alternative_bits"), 2u);
    const auto first = c.optimal(*s, c.arena.initial_state(), c.dfa.initial(), 0, kInf);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].rfind("transit(b1", 0), 0u);
  }
}

// §8.2 extra vector: F(p00) with b0 already at l0 (the initial label is not read).
TEST(RegretSymbolic, ReferenceInitialLabelNotRead) {
  RegretCase c("examples/tests/regret/problem_1.pddl", "F(p00)", 3);
  const auto s = c.solve(TrMode::monolithic);
  const RegretReport& r = s->report();
  EXPECT_EQ(r.min_budget, 1);
  EXPECT_EQ(r.budget, 2);
  EXPECT_EQ(r.regret, 0);
  EXPECT_TRUE(
      has_prefix(c.optimal(*s, c.arena.initial_state(), c.dfa.initial(), 0, kInf), "transit(b1"));
}

// §8.3 simple_problem and varying_boxes/p00 (f = 3, F(p01)): regret 0 and the counts.
TEST(RegretSymbolic, IrosSmallInstances) {
  struct Inst {
    std::string problem;
    std::uint64_t gu_states, gu_leaves, gbr_edges;
  };
  const Inst insts[] = {{"examples/iros23/simple_problem.pddl", 328, 8, 989},
                        {"examples/iros23/varying_boxes/p00.pddl", 1570, 16, 15055}};
  for (const Inst& in : insts) {
    SCOPED_TRACE(in.problem);
    RegretCase c(in.problem, "F(p01)", 3);
    for (TrMode tr : {TrMode::monolithic, TrMode::partitioned}) {
      SCOPED_TRACE(tr == TrMode::monolithic ? "monolithic" : "partitioned");
      const auto s = c.solve(tr);
      const RegretReport& r = s->report();
      EXPECT_EQ(r.min_budget, 12);
      EXPECT_EQ(r.budget, 15);
      EXPECT_EQ(r.regret, 0);
      EXPECT_EQ(r.graph_of_utility->states, in.gu_states);
      EXPECT_EQ(r.graph_of_utility->leaves, in.gu_leaves);
      EXPECT_EQ(r.graph_of_utility->leaf_values, range(12, 15));
      EXPECT_EQ(r.graph_of_best_response->states, in.gu_states);
      EXPECT_EQ(r.graph_of_best_response->leaves, in.gu_leaves);
      EXPECT_EQ(r.graph_of_best_response->edges, in.gbr_edges);
      EXPECT_EQ(*r.best_alternatives, range(12, 15));
      EXPECT_EQ(r.iterations.minmax, 12u);
      EXPECT_EQ(r.iterations.regret, 7u);
      const auto first = c.optimal(*s, c.arena.initial_state(), c.dfa.initial(), 0, kInf);
      EXPECT_TRUE(has_prefix(first, "transit(b0"));  // move the blocker first
    }
    // §9.4: B + 1 = 16, the reference's symbolic cooperative count.
    EXPECT_EQ(c.solve(TrMode::monolithic, true)->report().iterations.coop, 9u);
  }
}

// Every G^br state of the reference problems under several weights and budgets: the same
// values, optimal operators and best alternatives as the explicit oracle, and the same report.
TEST(RegretSymbolic, AgreesWithOracleOnReferenceProblems) {
  struct Run {
    std::string problem, formula;
    double f;
    std::optional<Value> budget;
  };
  const Run runs[] = {{"examples/tests/regret/problem.pddl", "F(p01) | F(p17)", 2, {}},
                      {"examples/tests/regret/problem.pddl", "F(p01) | F(p17)", 3, {}},
                      {"examples/tests/regret/problem.pddl", "F(p01) | F(p17)", 1, {}},
                      {"examples/tests/regret/problem.pddl", "F(p01) | F(p17)", 3, 20},
                      {"examples/tests/regret/problem_1.pddl", "F(p01) | F(p17)", 3, {}},
                      {"examples/tests/regret/problem_1.pddl", "F(p01) | F(p17)", 3, 4},
                      {"examples/tests/regret/problem_1.pddl", "F(p00)", 3, {}},
                      {"examples/tests/regret/problem.pddl", "F(p01 & p16)", 3, {}},
                      {"examples/iros23/simple_problem.pddl", "F(p01)", 3, 18}};
  for (const Run& run : runs) {
    SCOPED_TRACE(run.problem + " " + run.formula + " f=" + std::to_string(run.f));
    RegretCase c(run.problem, run.formula, run.f);
    RegretOptions o;
    o.budget.budget = run.budget;
    const auto ora = solve_regret_explicit(c.input(), o);
    for (TrMode tr : {TrMode::monolithic, TrMode::partitioned}) {
      SCOPED_TRACE(tr == TrMode::monolithic ? "monolithic" : "partitioned");
      o.engine = Engine::symbolic;
      o.tr = tr;
      const auto sym = solve_regret_symbolic(c.input(), o);
      const std::uint64_t n = expect_same_as_oracle(*sym, *ora, *c.game, c.view);
      if (ora->report().regret != kInf) {
        EXPECT_GE(n, 2u);  // the walk went beyond the initial state
      }
    }
  }
}

// Random small games (random_franka.hpp, a seed of its own): the symbolic engine (monolithic
// and partitioned alternately) agrees with the oracle at every G^br state and in the report,
// and the independent checker accepts its strategy and certifies its value.
TEST(RegretSymbolic, RandomGamesAgreeWithOracleAndChecker) {
  const std::string domain = randgame::read_file(kSrc + "/domains/franka-hri.pddl");
  ASSERT_FALSE(domain.empty());
  std::mt19937 rng(8020261);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int solved = 0, losing = 0, positive = 0;
  for (int n = 0; n < kRandomGames; ++n) {
    const randgame::RandomProblem p = randgame::random_problem(rng);
    pddl::TranslateOptions to;
    to.numeric_overrides["weight"] = pick(1, 3);
    const std::string text = p.pddl();
    SCOPED_TRACE("game " + std::to_string(n) + ":\n" + text);
    auto s = std::make_unique<symtest::GameCase>();
    s->arena = game::make_arena(pddl::translate_text(domain, text, to));
    std::vector<std::string> aps = randgame::propositions(p);
    std::shuffle(aps.begin(), aps.end(), rng);
    aps.resize(std::min<std::size_t>(aps.size(), std::size_t(pick(1, 3))));
    const std::string formula = randgame::random_formula(rng, aps, pick(1, 3));
    SCOPED_TRACE("formula " + formula);
    s->dfa = std::make_unique<ltlf::Dfa>(ltlf::translate(formula, *s->mgr));
    s->finish();
    RegretOptions o;
    if (pick(0, 2) == 0) o.budget.factor = {3, 2};
    const auto ora = solve_regret_explicit(regtest::input_of(*s), o);
    if (ora->report().min_budget != kInf && pick(0, 2) == 0) {
      o.budget.budget = ora->report().min_budget + pick(0, 4);
    }
    const auto ref = o.budget.budget ? solve_regret_explicit(regtest::input_of(*s), o) : nullptr;
    const RegretSolution& oracle = ref ? *ref : *ora;
    o.engine = Engine::symbolic;
    o.tr = n % 2 ? TrMode::monolithic : TrMode::partitioned;
    const auto sym = solve_regret_symbolic(regtest::input_of(*s), o);
    expect_same_as_oracle(*sym, oracle, *s->game, s->view);
    const RegretReport& r = oracle.report();
    if (r.min_budget == kInf) {
      ++losing;
      continue;
    }
    ++solved;
    if (r.regret > 0 && r.regret != kInf) ++positive;
    RegretCheckOptions co;
    co.all_optimal = pick(0, 1) == 1;
    const RegretCheckResult c =
        check_regret_strategy(CheckGame{*s->game, s->view}, r.budget, r.regret, *sym, co);
    EXPECT_TRUE(c.ok) << c.message;
    EXPECT_TRUE(c.optimality_certified) << c.message;
    if (::testing::Test::HasFailure()) break;  // one broken game is enough to debug
  }
  EXPECT_GE(solved, kRandomGames * 9 / 20);  // ≥ 495 solved games in the release build
  EXPECT_GT(losing, 0);
  EXPECT_GT(positive, 0);
  std::printf("regret symbolic random: %d solved, %d losing, %d with regret > 0\n", solved, losing,
              positive);
}

// Other turn models and a human bound (the counter is part of the state): the symbolic
// relations encode them, the oracle explores them; both agree everywhere.
TEST(RegretSymbolic, AgreesWithOracleOnOtherTurnModels) {
  struct Run {
    game::TurnModel turns;
    std::optional<std::uint32_t> bound;
  };
  for (const Run& run : {Run{game::TurnModel::sequential, {}}, Run{game::TurnModel::reactive, 1},
                         Run{game::TurnModel::alternating, 2}}) {
    SCOPED_TRACE(std::string(game::turn_model_name(run.turns)) + " bound " +
                 std::to_string(run.bound.value_or(0)));
    RegretCase c("examples/tests/regret/problem_1.pddl", "F(p01) | F(p17)", 3, run.turns,
                 run.bound);
    RegretOptions o;
    const auto ora = solve_regret_explicit(c.input(), o);
    for (TrMode tr : {TrMode::monolithic, TrMode::partitioned}) {
      o.engine = Engine::symbolic;
      o.tr = tr;
      const auto sym = solve_regret_symbolic(c.input(), o);
      const std::uint64_t n = expect_same_as_oracle(*sym, *ora, *c.game, c.view);
      std::printf("turns %s: regret %lld, %llu G^br states compared\n",
                  game::turn_model_name(run.turns), static_cast<long long>(ora->report().regret),
                  static_cast<unsigned long long>(n));
      if (ora->report().regret != kInf) {
        const RegretCheckResult r = check_regret_strategy(
            CheckGame{*c.game, c.view}, ora->report().budget, ora->report().regret, *sym);
        EXPECT_TRUE(r.ok) << r.message;
      }
    }
  }
}

TEST(RegretSymbolic, NoWinningStrategy) {
  // b1 starts in the human region: F(p00 & p11)-like tasks the human can always spoil.
  RegretCase c("examples/tests/regret/problem.pddl", "F(p01 & p16)", 3);
  const auto s = c.solve(TrMode::partitioned);
  EXPECT_EQ(s->report().min_budget, kInf);
  EXPECT_EQ(s->report().regret, kInf);
  EXPECT_FALSE(s->report().graph_of_utility.has_value());
  EXPECT_EQ(s->value(c.arena.initial_state(), c.dfa.initial(), 0, kInf), kInf);
}

TEST(RegretSymbolic, LimitsStopWithTheirErrorKind) {
  RegretCase c("examples/tests/regret/problem.pddl", "F(p01) | F(p17)", 3);
  RegretOptions o;
  o.engine = Engine::symbolic;
  o.node_limit = 3000;
  try {
    solve_regret_symbolic(c.input(), o);
    ADD_FAILURE() << "no node-limit error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::node_limit) << e.what();
  }
  o.node_limit = 0;
  o.deadline = Deadline::after_seconds(-1);
  try {
    solve_regret_symbolic(c.input(), o);
    ADD_FAILURE() << "no time-limit error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::time_limit) << e.what();
  }
  // The limits are removed again: the same manager solves the game afterwards.
  o.deadline = Deadline{};
  EXPECT_EQ(solve_regret_symbolic(c.input(), o)->report().regret, 11);
}

TEST(RegretSymbolic, BadBudget) {
  RegretCase c("examples/tests/regret/problem_1.pddl", "F(p01) | F(p17)", 3);
  RegretOptions o;
  o.engine = Engine::symbolic;
  o.budget.budget = 3;  // below the min budget 4
  EXPECT_THROW(solve_regret_symbolic(c.input(), o), Error);
  o.budget.budget = 4;
  const auto s = solve_regret_symbolic(c.input(), o);
  EXPECT_EQ(s->report().budget, 4);
  EXPECT_NE(s->report().regret, kInf);
}

}  // namespace
}  // namespace quasar::synth
