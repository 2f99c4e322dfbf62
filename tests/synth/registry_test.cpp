// The solver registry: the table's shape, the choice of a row (defaults, validation and its
// messages), the settling of an algorithm across objectives, and the budget checks.
#include "synth/registry.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "common/error.hpp"

namespace {

using quasar::Error;
using quasar::ErrorKind;
using namespace quasar::synth;
using O = Objective;
using A = Algorithm;

std::string usage_message(const SolverRequest& q) {
  try {
    choose_solver(q);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    return e.message();
  }
  ADD_FAILURE() << "no error";
  return "";
}

SolverRequest request(O o, Engine e, std::optional<A> a = std::nullopt,
                      std::optional<ExplicitStore> s = std::nullopt) {
  SolverRequest q;
  q.objective = o;
  q.engine = e;
  q.algorithm = a;
  q.store = s;
  return q;
}

TEST(Registry, EveryObjectiveHasOneDefaultPerEngineAndNamesAreUnique) {
  std::set<std::string> names;
  for (const auto& r : solver_rows()) {
    EXPECT_TRUE(names.insert(r.name).second) << r.name;
    EXPECT_NE(r.solve, nullptr) << r.name;
    EXPECT_EQ(r.store.has_value(), r.engine == Engine::explicit_state) << r.name;
  }
  for (const auto& o : quasar::settings::Table<O>::entries)
    for (Engine e : {Engine::explicit_state, Engine::symbolic}) {
      int defaults = 0, rows = 0;
      for (const auto& r : solver_rows())
        if (r.engine == e && r.objectives.contains(o.value)) {
          ++rows;
          defaults += r.is_default;
        }
      EXPECT_EQ(defaults, rows ? 1 : 0) << o.name << " " << quasar::settings::name(e);
    }
}

TEST(Registry, DefaultsAreTodays) {
  EXPECT_STREQ(choose_solver(request(O::minmax, Engine::explicit_state)).row->name,
               "explicit-compact");
  EXPECT_STREQ(choose_solver(request(O::minmax, Engine::explicit_state, A::vi)).row->name,
               "explicit-compact");
  EXPECT_STREQ(
      choose_solver(request(O::coop, Engine::explicit_state, std::nullopt, ExplicitStore::graph))
          .row->name,
      "explicit-vi");
  EXPECT_STREQ(choose_solver(request(O::minmax, Engine::explicit_state, A::dijkstra)).row->name,
               "explicit-dijkstra");
  EXPECT_STREQ(choose_solver(request(O::qual, Engine::symbolic)).row->name, "symbolic-vi");
  EXPECT_STREQ(choose_solver(request(O::regret, Engine::symbolic)).row->name, "regret-symbolic");
  EXPECT_STREQ(choose_solver(request(O::regret, Engine::explicit_state, A::vi)).row->name,
               "regret-vi");
  // Regret on the explicit engine defaults to the fast algorithm (the oracle is named: vi).
  EXPECT_STREQ(choose_solver(request(O::regret, Engine::explicit_state)).row->name, "regret-fast");
  EXPECT_EQ(default_algorithm(O::regret, Engine::explicit_state), A::fast);
  EXPECT_EQ(default_algorithm(O::regret, Engine::symbolic), A::vi);
  EXPECT_STREQ(choose_solver(request(O::best_effort, Engine::explicit_state)).row->name,
               "admissible");
  // Value iteration iterates over the full product by default, the others the reachable.
  EXPECT_EQ(choose_solver(request(O::minmax, Engine::explicit_state)).domain, ProductDomain::full);
  EXPECT_EQ(choose_solver(request(O::minmax, Engine::symbolic, A::cost_layered)).domain,
            ProductDomain::reachable);
  SolverRequest q = request(O::minmax, Engine::explicit_state, A::dijkstra);
  q.domain = ProductDomain::full;
  EXPECT_EQ(choose_solver(q).domain, ProductDomain::full);
  EXPECT_TRUE(choose_solver(q).notes.empty());
  // A product the solver does not take is reported, not silently dropped.
  q = request(O::regret, Engine::explicit_state);
  q.domain = ProductDomain::full;
  ASSERT_EQ(choose_solver(q).notes.size(), 1U);
  EXPECT_NE(choose_solver(q).notes[0].find("--product full is ignored"), std::string::npos);
}

TEST(Registry, StochasticObjectivesAreRows) {
  // One row per objective: only probability takes a budget.
  const SolverRow* e = choose_solver(request(O::expected, Engine::explicit_state)).row;
  const SolverRow* p = choose_solver(request(O::probability, Engine::explicit_state)).row;
  EXPECT_STREQ(e->name, "stochastic-expected");
  EXPECT_STREQ(p->name, "stochastic-budget");
  EXPECT_TRUE(e->needs_game && p->needs_game);
  EXPECT_FALSE(takes_budget(O::expected));
  EXPECT_TRUE(takes_budget(O::probability));
  EXPECT_NE(budget_objectives_text().find("probability"), std::string::npos);
  EXPECT_EQ(budget_objectives_text().find("expected"), std::string::npos);
  // The compact store has no stochastic solver.
  EXPECT_THROW(choose_solver(request(O::expected, Engine::explicit_state, std::nullopt,
                                     ExplicitStore::compact)),
               quasar::Error);
}

TEST(Registry, DijkstraHasNoIterations) {
  EXPECT_EQ(choose_solver(request(O::minmax, Engine::explicit_state, A::dijkstra)).row->iterations,
            nullptr);
  EXPECT_NE(choose_solver(request(O::minmax, Engine::explicit_state)).row->iterations, nullptr);
}

TEST(Registry, MismatchesNameWhatWouldFit) {
  EXPECT_EQ(usage_message(request(O::minmax, Engine::explicit_state, A::cost_layered)),
            "the cost-layered algorithm runs on the symbolic engine only (--objective minmax on "
            "the explicit engine: --algorithm vi or dijkstra)");
  EXPECT_EQ(usage_message(request(O::qual, Engine::explicit_state, A::dijkstra)),
            "the dijkstra algorithm solves minmax and coop only (--objective qual on the "
            "explicit engine: --algorithm vi)");
  EXPECT_EQ(usage_message(request(O::minmax, Engine::explicit_state, A::fast)),
            "the fast algorithm solves regret only (--objective minmax on the explicit engine: "
            "--algorithm vi or dijkstra)");
  EXPECT_EQ(usage_message(request(O::regret, Engine::symbolic, A::fast)),
            "the fast algorithm runs on the explicit engine only (--objective regret on the "
            "symbolic engine: --algorithm vi)");
  // --objective admissible on the symbolic engine is the admissible-symbolic row now
  // (tests/io/admissible_symbolic_test.cpp).
  EXPECT_EQ(usage_message(request(O::minmax, Engine::symbolic, A::vi, ExplicitStore::graph)),
            "--explicit-store applies to the explicit engine only");
  EXPECT_EQ(usage_message(
                request(O::regret, Engine::explicit_state, std::nullopt, ExplicitStore::compact)),
            "the compact explicit store solves minmax, coop and qual only");
  EXPECT_EQ(usage_message(
                request(O::minmax, Engine::explicit_state, A::dijkstra, ExplicitStore::compact)),
            "the compact explicit store runs vi only (--algorithm dijkstra needs another store)");
}

TEST(Registry, SettleKeepsTheFastestAcrossObjectives) {
  // A regret scenario's fast, switched to min-max, is min-max's fastest (Dijkstra) ...
  EXPECT_EQ(settle_algorithm(O::minmax, Engine::explicit_state, A::fast), A::dijkstra);
  EXPECT_EQ(settle_algorithm(O::regret, Engine::explicit_state, A::dijkstra), A::fast);
  // ... qual has none, so its default; an algorithm that applies stays.
  EXPECT_EQ(settle_algorithm(O::qual, Engine::explicit_state, A::fast), A::vi);
  EXPECT_EQ(settle_algorithm(O::regret, Engine::explicit_state, A::fast), std::nullopt);
  EXPECT_EQ(settle_algorithm(O::regret, Engine::explicit_state, A::vi), std::nullopt);
  EXPECT_EQ(settle_algorithm(O::minmax, Engine::symbolic, A::dijkstra), A::vi);
  EXPECT_EQ(settle_algorithm(O::regret, Engine::symbolic, A::cost_layered), A::vi);
  EXPECT_EQ(settle_algorithm(O::minmax, Engine::explicit_state, A::cost_layered), A::vi);
}

TEST(Registry, BudgetChecks) {
  EXPECT_EQ(budget_objectives_text(),
            "regret, admissible, admissible-winning, best-effort or probability");
  EXPECT_THROW(check_budget(O::minmax, 3, "--budget", ""), Error);
  EXPECT_THROW(check_budget(O::regret, 3, "--budget", "1.5"), Error);
  EXPECT_THROW(check_budget(O::regret, -1, "--budget", ""), Error);
  EXPECT_THROW(check_budget(O::regret, std::nullopt, "--budget", "0.5"), Error);
  const BudgetChoice c = check_budget(O::admissible, std::nullopt, "--budget", "1.5");
  EXPECT_EQ(c.factor.num, 3);
  EXPECT_EQ(c.factor.den, 2);
  try {
    check_budget(O::coop, std::nullopt, "--budget", "2");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.message(),
              "--budget / --reg-factor need --objective regret, admissible, "
              "admissible-winning, best-effort or probability");
  }
}

}  // namespace
