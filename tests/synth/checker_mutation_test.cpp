// The checker bites on real games: on random franka-hri games (small and larger) with
// random tasks, for every objective, the engines' strategies are accepted and mutated
// claims are rejected — a wrong initial value, a non-optimal or losing first move, a raised
// value somewhere in the product (certification). And a game builder that shares nothing
// with game::explore / game::build_compact_game (a naive interpreter of the grounded
// operators, reactive rule as arena.hpp states it) builds the same games, so a bug in
// building the game shows even though every engine reads the same graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <random>
#include <set>

#include "ltlf/translate.hpp"
#include "pddl/pddl.hpp"
#include "random_franka.hpp"
#include "symbolic_test_util.hpp"
#include "tests/common/workload.hpp"

namespace quasar::synth::symtest {
namespace {

constexpr int kGames = quasar::test::workload(240, 40);

using randgame::random_problem;
using randgame::random_task;
using randgame::RandomProblem;
using randgame::read_file;
using Values = std::vector<std::uint32_t>;

bool holds(const std::vector<pddl::Literal>& lits, const Values& s) {
  return std::all_of(lits.begin(), lits.end(),
                     [&](const pddl::Literal& l) { return (s[l.var] == l.value) == l.positive; });
}
Values apply(const pddl::Operator& op, const Values& s) {
  Values out = s;
  for (const auto& e : op.effects)
    if (holds(e.condition, s)) out[e.var] = e.value;
  return out;
}

/// Per state (by values): per robot operator, the sorted targets of its responses.
using NaiveGame = std::map<Values, std::map<std::uint32_t, std::vector<Values>>>;

/// Reactive, unbounded: robot op a in s gives t; the human passes, or applies an operator
/// whose precondition holds in s and in t, to t.
NaiveGame naive_game(const game::Arena& arena) {
  const pddl::Task& task = arena.task;
  NaiveGame g;
  std::vector<Values> queue{task.initial};
  g[task.initial];
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const Values s = queue[i];
    auto& choices = g[s];
    for (std::uint32_t a : arena.robot_ops) {
      if (!holds(task.operators[a].precondition, s)) continue;
      const Values t = apply(task.operators[a], s);
      std::vector<Values> resp{t};
      for (std::uint32_t h : arena.human_ops)
        if (holds(task.operators[h].precondition, s) && holds(task.operators[h].precondition, t))
          resp.push_back(apply(task.operators[h], t));
      for (const Values& y : resp)
        if (g.emplace(y, std::map<std::uint32_t, std::vector<Values>>{}).second) queue.push_back(y);
      std::sort(resp.begin(), resp.end());
      g[s][a] = resp;
      (void)choices;
    }
  }
  return g;
}

NaiveGame from_explored(const game::ExplicitGame& eg) {
  NaiveGame g;
  const auto& gr = eg.graph;
  for (std::uint32_t s = 0; s < gr.num_states(); ++s) {
    auto& choices = g[state_of(eg, s)];
    for (std::uint32_t c = gr.choice_begin[s]; c < gr.choice_begin[s + 1]; ++c) {
      std::vector<Values> resp;
      for (std::uint32_t r = gr.resp_begin[c]; r < gr.resp_begin[c + 1]; ++r)
        resp.push_back(state_of(eg, gr.resp_target[r]));
      std::sort(resp.begin(), resp.end());
      choices[gr.choice_op[c]] = resp;
    }
  }
  return g;
}

NaiveGame from_compact(const game::CompactGame& cg) {
  NaiveGame g;
  auto vals = [&](std::uint32_t id) { return Values(cg.values(id).begin(), cg.values(id).end()); };
  for (std::uint32_t s = 0; s < cg.num_ids(); ++s) {
    if (!cg.reachable[s]) continue;
    auto& choices = g[vals(s)];
    for (std::uint32_t c = cg.choice_begin[s]; c < cg.choice_end[s]; ++c) {
      std::vector<Values> resp{vals(cg.target[c])};
      const auto hs = cg.human(cg.base(c));
      const auto ex = cg.exclusions(c);
      for (std::uint32_t i = 0; i < hs.size(); ++i)
        if (std::find(ex.begin(), ex.end(), i) == ex.end()) resp.push_back(vals(hs[i]));
      std::sort(resp.begin(), resp.end());
      choices[cg.choice_op[c]] = resp;
    }
  }
  return g;
}

/// The solution's strategy and values with overrides at one product state.
struct Mutant {
  const Solution& base;
  Values state;
  std::uint32_t z = 0;
  std::optional<std::vector<std::uint32_t>> ops;
  std::optional<dd::Value> value;

  StrategyFn strategy() const {
    return [this](std::span<const std::uint32_t> s, std::uint32_t zz) {
      if (ops && zz == z && std::equal(s.begin(), s.end(), state.begin(), state.end())) return *ops;
      return base.optimal_ops(s, zz);
    };
  }
  ValueFn values() const {
    return [this](std::span<const std::uint32_t> s, std::uint32_t zz) {
      if (value && zz == z && std::equal(s.begin(), s.end(), state.begin(), state.end()))
        return *value;
      return base.value(s, zz);
    };
  }
};

struct Rejections {
  int value = 0, move = 0, cert = 0;
};

/// Solves `s` for `obj` with the explicit, compact and symbolic engines; the checker must
/// accept each strategy and reject its mutations: a wrong initial value, a non-optimal
/// (qualitative: losing) first move, a raised value at some winning product state. Returns
/// the game's value.
dd::Value mutate_every_engine(GameCase& s, Objective obj, Rejections& rej) {
  auto cgp = std::make_shared<game::CompactGame>(game::build_compact_game(s.arena));
  const auto ex = solve_explicit(s.game, s.product, obj);
  const auto cs = solve_compact(cgp, s.view, obj);
  SymbolicOptions so;
  so.objective = obj;
  const auto sym = solve_symbolic(s.arena, *s.dfa, s.view.props, so);
  const CheckGame g{*s.game, s.view};
  for (const Solution* sol :
       {static_cast<const Solution*>(ex.get()), static_cast<const Solution*>(cs.get()),
        static_cast<const Solution*>(sym.get())}) {
    const CheckResult ok = check_solution(g, *sol);
    EXPECT_TRUE(ok.ok) << ok.message;
    if (!ok.ok) continue;
    const dd::Value v = sol->initial_value();
    const Values init = state_of(*s.game, s.game->graph.initial);
    const std::uint32_t z0 = s.view.initial;
    Mutant m{*sol, init, z0, {}, {}};
    // A wrong initial value.
    const dd::Value wrong = v == dd::kInf ? 0 : (obj == Objective::qual ? dd::kInf : v + 1);
    if (!(obj == Objective::qual && v == dd::kInf)) {
      EXPECT_FALSE(check_strategy(g, obj, wrong, m.strategy(), m.values()).ok)
          << "claimed " << wrong << " for " << v;
      ++rej.value;
    }
    if (v == dd::kInf || s.view.accepting[z0]) continue;
    // A first move that is not optimal (min-max/coop: Q > W; qualitative: losing).
    const auto opt = sol->optimal_ops(init, z0);
    const auto& pg = *s.product;
    const std::uint32_t p0 = pg.graph.initial;
    for (std::uint32_t c = pg.graph.choice_begin[p0]; c < pg.graph.choice_begin[p0 + 1]; ++c) {
      const std::uint32_t op = pg.graph.choice_op[c];
      if (std::find(opt.begin(), opt.end(), op) != opt.end()) continue;
      dd::Value q = obj == Objective::coop ? dd::kInf : 0;
      for (std::uint32_t r = pg.graph.resp_begin[c]; r < pg.graph.resp_begin[c + 1]; ++r) {
        const std::uint32_t t = pg.graph.resp_target[r];
        const dd::Value w = ex->value(state_of(*s.game, pg.game_state[t]), pg.dfa_state[t]);
        q = obj == Objective::coop ? std::min(q, w) : std::max(q, w);
      }
      const bool worse = obj == Objective::qual
                             ? q == dd::kInf
                             : (q == dd::kInf || q + pg.graph.choice_cost[c] > v);
      if (!worse) continue;
      m.ops = std::vector<std::uint32_t>{op};
      EXPECT_FALSE(check_strategy(g, obj, v, m.strategy(), m.values()).ok)
          << "non-optimal first move " << op << " accepted";
      ++rej.move;
      m.ops.reset();
      break;
    }
    // A raised value at a non-accepting winning product state breaks certification.
    if (obj == Objective::qual) continue;
    for (std::uint32_t p = 0; p < pg.graph.num_states(); ++p) {
      if (pg.accepting[p]) continue;
      const Values st = state_of(*s.game, pg.game_state[p]);
      const dd::Value w = sol->value(st, pg.dfa_state[p]);
      if (w == dd::kInf || (p == p0)) continue;
      Mutant raised{*sol, st, pg.dfa_state[p], {}, w + 1};
      EXPECT_FALSE(check_strategy(g, obj, v, raised.strategy(), raised.values()).ok)
          << "raised value at product state " << p << " certified";
      ++rej.cert;
      break;
    }
  }
  return ex->initial_value();
}

/// explore() and the compact builder against the naive interpreter.
void check_builders(const GameCase& s) {
  const NaiveGame naive = naive_game(s.arena);
  EXPECT_TRUE(naive == from_explored(*s.game)) << "explore() differs from the naive builder";
  const game::CompactGame cg = game::build_compact_game(s.arena);
  EXPECT_TRUE(naive == from_compact(cg)) << "compact game differs from the naive builder";
}

TEST(CheckerMutation, RandomGamesEveryObjective) {
  const std::string dir = std::string(QUASAR_SOURCE_DIR) + "/domains/";
  const std::string domain = read_file(dir + "franka-hri.pddl");
  ASSERT_FALSE(domain.empty());
  std::mt19937 rng(20261215);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Rejections rej;
  int builder_checked = 0;
  for (int n = 0; n < kGames; ++n) {
    const RandomProblem p = random_problem(rng, n % 4 == 3 ? 1 : 0);  // a quarter larger
    pddl::TranslateOptions to;
    to.numeric_overrides["weight"] = pick(1, 3);
    const std::string text = p.pddl();
    SCOPED_TRACE("game " + std::to_string(n) + ":\n" + text);
    GameCase s;
    s.arena = game::make_arena(pddl::translate_text(domain, text, to), game::ArenaOptions{});
    const std::string formula = random_task(rng, p);
    SCOPED_TRACE("formula " + formula);
    s.dfa = std::make_unique<ltlf::Dfa>(ltlf::translate(formula, *s.mgr));
    s.finish();
    check_builders(s);
    ++builder_checked;
    const Objective obj =
        std::array{Objective::minmax, Objective::coop, Objective::qual}[std::size_t(n % 3)];
    mutate_every_engine(s, obj, rej);
    if (::testing::Test::HasFailure()) break;
  }
  // The mutations must actually have been tried on many games.
  EXPECT_EQ(builder_checked, kGames);
  EXPECT_GT(rej.value, kGames);
  EXPECT_GT(rej.move, kGames / 10);
  EXPECT_GT(rej.cert, kGames / 10);
}

// The reference's games of REFERENCE-SEMANTICS.md §8.1 (examples/tests/games: problem.pddl
// with its five formulas, the arch problem with its support facts), built from the PDDL and
// LTLf text, for every objective: the same mutations on every engine, and the builders
// against the naive interpreter.
TEST(CheckerMutation, ReferenceGamesEveryObjective) {
  const std::string src = std::string(QUASAR_SOURCE_DIR);
  const std::string domain = read_file(src + "/domains/franka-hri.pddl");
  struct Ref {
    std::string problem, formula;
    std::vector<std::string> facts;
  };
  std::vector<Ref> refs = {
      {"problem.pddl", "F(p00 & p11)", {}},
      {"problem.pddl", "F(p01 & XF(p17))", {}},
      {"problem.pddl", "F(p11 & p06 & F(p07 & F(p06)))", {}},
      {"problem.pddl", "F(p01 & p16 & F(p17 & F(p16)))", {}},
      {"problem.pddl", "F(p01 | p11)", {}},
  };
#if !QUASAR_TEST_SANITIZED  // the arch games are the heaviest: release build only
  refs.push_back({"problem_arch1.pddl",
                  "F(p00 & p12 & p21) & G(~(p00 & p21) -> ~(p12))",
                  {"support(l0)", "support(l1)", "top(l2)"}});
#endif
  Rejections rej;
  int games = 0, lost = 0;
  for (const Ref& r : refs) {
    const std::string problem = read_file(src + "/examples/tests/games/" + r.problem);
    ASSERT_FALSE(problem.empty()) << r.problem;
    for (const Objective obj : {Objective::minmax, Objective::coop, Objective::qual}) {
      SCOPED_TRACE(r.problem + " " + r.formula + " " + settings::name(obj));
      pddl::TranslateOptions to;
      to.numeric_overrides["weight"] = 1;
      to.facts = r.facts;
      GameCase s;
      s.arena = game::make_arena(pddl::translate_text(domain, problem, to), game::ArenaOptions{});
      s.dfa = std::make_unique<ltlf::Dfa>(ltlf::translate(r.formula, *s.mgr));
      s.finish();
      check_builders(s);
      const Rejections before = rej;
      const dd::Value v = mutate_every_engine(s, obj, rej);
      ++games;
      if (v == dd::kInf) {
        ++lost;
        continue;
      }
      if (obj == Objective::minmax) {  // coop/qual may have no worse first move
        EXPECT_GT(rej.move, before.move) << "no first move was mutated";
      }
      if (obj != Objective::qual) {
        EXPECT_GT(rej.cert, before.cert) << "no value was raised";
      }
    }
  }
  EXPECT_EQ(games, int(refs.size()) * 3);
  EXPECT_GT(lost, 0);
  EXPECT_LT(lost, games / 2);
  // Every engine of every game had its value mutated (a lost qualitative game has no claim).
  EXPECT_GE(rej.value, (games - lost) * 3);
  EXPECT_GT(rej.move, games);
  std::cout << games << " games (" << lost << " lost): " << rej.value << " wrong values, "
            << rej.move << " wrong first moves, " << rej.cert << " raised values rejected\n";
}

}  // namespace
}  // namespace quasar::synth::symtest
