// Shared helpers of the symbolic-engine tests: hand-built DFAs (from a letter function, so
// they do not depend on the LTLf translator), a solved setup (arena + DFA + explicit
// product) and the engine-agreement check (values and optimal operators at every
// reachable product state, iteration counts, checker acceptance).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "../game/franka_fixture.hpp"
#include "dd/dd.hpp"
#include "game/arena.hpp"
#include "game/explicit_game.hpp"
#include "ltlf/dfa.hpp"
#include "synth/checker.hpp"
#include "synth/compact.hpp"
#include "synth/explicit.hpp"
#include "synth/symbolic_engine.hpp"

namespace quasar::synth::symtest {

using Letter = std::vector<bool>;
using DeltaFn = std::function<std::uint32_t(std::uint32_t, const Letter&)>;

/// A complete DFA over `props` with states 0..n-1, initial 0, from a transition function
/// on letters (every letter enumerated; guards are ORs of minterms).
inline std::unique_ptr<ltlf::Dfa> make_dfa(dd::Manager& m, const std::vector<std::string>& props,
                                           std::uint32_t n, const std::vector<bool>& accepting,
                                           const DeltaFn& delta) {
  std::vector<dd::Var> vars = m.new_vars(props.size());
  auto dfa = std::make_unique<ltlf::Dfa>(m, props, vars);
  for (std::uint32_t q = 0; q < n; ++q) dfa->add_state(accepting[q]);
  dfa->set_initial(0);
  const std::size_t k = props.size();
  for (std::uint32_t q = 0; q < n; ++q) {
    for (std::uint64_t bits = 0; bits < (std::uint64_t{1} << k); ++bits) {
      Letter l(k);
      dd::Bdd g = m.bdd_true();
      for (std::size_t i = 0; i < k; ++i) {
        l[i] = ((bits >> i) & 1u) != 0;
        g &= l[i] ? m.var(vars[i]) : m.nvar(vars[i]);
      }
      dfa->add_edge(q, delta(q, l), g);
    }
  }
  return dfa;
}

/// F(goal) & G(safe): 0 = not yet, 1 = done (accepting), 2 = violated (sink).
inline std::unique_ptr<ltlf::Dfa> reach_safe(dd::Manager& m, const std::vector<std::string>& props,
                                             std::function<bool(const Letter&)> goal,
                                             std::function<bool(const Letter&)> safe) {
  return make_dfa(m, props, 3, {false, true, false},
                  [=](std::uint32_t q, const Letter& l) -> std::uint32_t {
                    if (q == 2 || !safe(l)) return 2;
                    if (q == 1 || goal(l)) return 1;
                    return 0;
                  });
}
inline std::unique_ptr<ltlf::Dfa> eventually(dd::Manager& m, const std::vector<std::string>& props,
                                             std::function<bool(const Letter&)> goal) {
  return make_dfa(m, props, 2, {false, true},
                  [=](std::uint32_t q, const Letter& l) -> std::uint32_t {
                    return (q == 1 || goal(l)) ? 1 : 0;
                  });
}

/// F(a & X F(b)) over props {a, b}.
inline std::unique_ptr<ltlf::Dfa> eventually_then(dd::Manager& m, const std::string& a,
                                                  const std::string& b) {
  return make_dfa(m, {a, b}, 3, {false, false, true},
                  [](std::uint32_t q, const Letter& l) -> std::uint32_t {
                    if (q == 2) return 2;
                    if (q == 1) return l[1] ? 2 : 1;
                    return l[0] ? 1 : 0;
                  });
}

/// F(a & b & F(c & F(b))) over props {a, b, c} (the reference's third formula, e.g.
/// F(p11 & p06 & F(p07 & F(p06))) with a = p11, b = p06, c = p07).
inline std::unique_ptr<ltlf::Dfa> nested(dd::Manager& m, const std::string& a, const std::string& b,
                                         const std::string& c) {
  // 0: nothing yet; 1: need F(c & F b); 2: need F b; 3: done.
  return make_dfa(m, {a, b, c}, 4, {false, false, false, true},
                  [](std::uint32_t q, const Letter& l) -> std::uint32_t {
                    auto from1 = [&]() -> std::uint32_t { return l[2] ? (l[1] ? 3 : 2) : 1; };
                    switch (q) {
                      case 0:
                        return (l[0] && l[1]) ? from1() : 0;
                      case 1:
                        return from1();
                      case 2:
                        return l[1] ? 3 : 2;
                      default:
                        return 3;
                    }
                  });
}

/// Everything one comparison needs. Members are destroyed in reverse order: the manager last.
struct GameCase {
  std::unique_ptr<dd::Manager> mgr = std::make_unique<dd::Manager>();
  game::Arena arena;
  std::unique_ptr<ltlf::Dfa> dfa;
  game::DfaView view;
  std::shared_ptr<game::ExplicitGame> game;
  std::shared_ptr<game::ProductGame> product;

  /// Call after arena and dfa are set.
  void finish() {
    view = game::dfa_view(*dfa, arena.task, game::reference_aliases(arena.task));
    game = std::make_shared<game::ExplicitGame>(game::explore(arena));
    product = std::make_shared<game::ProductGame>(game::build_product(*game, view));
  }
};

inline game::Arena franka_arena(const game::testing::FrankaProblem& p, std::int64_t f,
                                bool unit_costs, game::TurnModel turns = game::TurnModel::reactive,
                                std::optional<std::uint32_t> bound = {}) {
  game::ArenaOptions o;
  o.turns = turns;
  o.human_bound = bound;
  o.unit_costs = unit_costs;
  return game::make_arena(game::testing::franka_task(p, f, turns == game::TurnModel::alternating),
                          o);
}

struct Outcome {
  dd::Value value = dd::kInf;
  std::uint32_t iterations = 0;
  std::uint32_t layers = 0;  ///< cost-layered (minmax/coop only)
  /// Symbolic value iteration / attractor on the reference's domain (reachable game ×
  /// every DFA state, §5.1): the count the reference reports.
  std::uint32_t ref_iterations = 0;
  std::uint64_t bool_vars = 0;
};

inline std::vector<std::uint32_t> state_of(const game::ExplicitGame& g, std::uint32_t s) {
  return {g.state_values.begin() + std::ptrdiff_t(s) * g.num_vars,
          g.state_values.begin() + std::ptrdiff_t(s + 1) * g.num_vars};
}

/// The other explicit engines against the oracle (value iteration on the graph store) at
/// every product state of `pg`: Dijkstra (min-max / cooperative: values; optimal operators
/// when no cost is 0) and the compact engine on both domains (values, optimal operators,
/// iterations: reachable = the oracle's, full = `ref_iterations` when given).
inline void compare_explicit_variants(GameCase& s, Objective obj, const ExplicitSolution& ex,
                                      std::optional<std::uint32_t> ref_iterations) {
  const game::ProductGame& pg = *s.product;
  bool zero_cost = false;
  for (auto c : pg.graph.choice_cost) zero_cost = zero_cost || c == 0;
  std::unique_ptr<Solution> dij;
  if (obj != Objective::qual) {
    ExplicitOptions o;
    o.algorithm = ExplicitAlgorithm::dijkstra;
    dij = solve_explicit(s.game, s.product, obj, o);
  }
  auto cg = std::make_shared<game::CompactGame>(game::build_compact_game(s.arena));
  EXPECT_EQ(cg->num_reachable, s.game->graph.num_states());
  EXPECT_EQ(cg->num_edges(), s.game->graph.num_edges());
  EXPECT_EQ(cg->reference_edges(), game::reference_edges(s.game->graph, s.arena.turns));
  for (const bool full : {false, true}) {
    SCOPED_TRACE(full ? "compact engine, full product" : "compact engine, reachable product");
    CompactOptions co;
    co.full_product = full;
    auto cs = solve_compact(cg, s.view, obj, co);
    EXPECT_EQ(cs->initial_value(), ex.initial_value());
    if (!full) {
      EXPECT_EQ(cs->iterations(), ex.iterations());
      EXPECT_EQ(cs->num_product_states(), pg.graph.num_states());
    } else if (ref_iterations) {
      EXPECT_EQ(cs->iterations(), *ref_iterations);
    }
    if (full) {
      EXPECT_EQ(cs->num_product_states(), std::uint64_t(cg->num_reachable) * s.view.num_states);
    }
    std::uint32_t bad = 0;
    for (std::uint32_t p = 0; p < pg.graph.num_states() && bad < 5; ++p) {
      const auto st = state_of(*s.game, pg.game_state[p]);
      const std::uint32_t z = pg.dfa_state[p];
      if (cs->value(st, z) != ex.value(st, z)) {
        ++bad;
        ADD_FAILURE() << "compact value differs at product state " << p << ": " << cs->value(st, z)
                      << " vs " << ex.value(st, z);
      }
      // With an early stop (qualitative) the full domain may know fewer strategies.
      if (!(full && obj == Objective::qual) && cs->optimal_ops(st, z) != ex.optimal_ops(st, z)) {
        ++bad;
        ADD_FAILURE() << "compact optimal operators differ at product state " << p;
      }
      if (dij && dij->value(st, z) != ex.value(st, z)) {
        ++bad;
        ADD_FAILURE() << "dijkstra value differs at product state " << p;
      }
      if (dij && !zero_cost && dij->optimal_ops(st, z) != ex.optimal_ops(st, z)) {
        ++bad;
        ADD_FAILURE() << "dijkstra optimal operators differ at product state " << p;
      }
    }
    const CheckResult cr = check_solution(CheckGame{*s.game, s.view}, *cs);
    EXPECT_TRUE(cr.ok) << cr.message;
  }
  if (dij) {
    const CheckResult cr = check_solution(CheckGame{*s.game, s.view}, *dij);
    EXPECT_TRUE(cr.ok) << "dijkstra: " << cr.message;
  }
}

/// Solves with the explicit engine and the requested symbolic variants; asserts agreement
/// at every reachable product state and that the checker accepts every symbolic strategy.
inline Outcome compare_engines(GameCase& s, Objective obj,
                               std::vector<TrMode> trs = {TrMode::monolithic, TrMode::partitioned},
                               bool cost_layered = true, bool compare_ops = true) {
  Outcome out;
  auto ex = solve_explicit(s.game, s.product, obj);
  out.value = ex->initial_value();
  out.iterations = ex->iterations();
  const game::ProductGame& pg = *s.product;
  struct Variant {
    SymbolicAlgorithm alg;
    ProductDomain domain;
    game::RelationForm form = game::RelationForm::framed;
    game::StateOrder order = game::StateOrder::automatic;
    game::HumanRestrict restrict = game::HumanRestrict::conjoin;
  };
  // The framed relations (default) and, as the cross-check, the full ones.
  std::vector<Variant> variants = {
      {SymbolicAlgorithm::value_iteration, ProductDomain::reachable},
      {SymbolicAlgorithm::value_iteration, ProductDomain::full},
      {SymbolicAlgorithm::value_iteration, ProductDomain::full, game::RelationForm::full},
      // Both state-bit orders, whichever the automatic choice picked.
      {SymbolicAlgorithm::value_iteration, ProductDomain::reachable, game::RelationForm::framed,
       game::StateOrder::by_variable},
      {SymbolicAlgorithm::value_iteration, ProductDomain::reachable, game::RelationForm::framed,
       game::StateOrder::interleaved},
      // The human parts simplified against / not restricted to the robot's moves.
      {SymbolicAlgorithm::value_iteration, ProductDomain::reachable, game::RelationForm::framed,
       game::StateOrder::automatic, game::HumanRestrict::simplify},
      {SymbolicAlgorithm::value_iteration, ProductDomain::reachable, game::RelationForm::framed,
       game::StateOrder::automatic, game::HumanRestrict::none}};
  if (cost_layered && obj != Objective::qual) {
    variants.push_back({SymbolicAlgorithm::cost_layered, ProductDomain::reachable});
    variants.push_back(
        {SymbolicAlgorithm::cost_layered, ProductDomain::reachable, game::RelationForm::full});
    variants.push_back({SymbolicAlgorithm::cost_layered, ProductDomain::reachable,
                        game::RelationForm::framed, game::StateOrder::interleaved});
    for (auto r : {game::HumanRestrict::simplify, game::HumanRestrict::none})
      variants.push_back({SymbolicAlgorithm::cost_layered, ProductDomain::reachable,
                          game::RelationForm::framed, game::StateOrder::automatic, r});
  }
  std::optional<std::uint32_t> layers;
  std::optional<std::uint32_t> ref_iters;
  for (TrMode tr : trs) {
    for (const Variant& var : variants) {
      const bool reference = var.domain == ProductDomain::full;
      const bool full = var.form == game::RelationForm::full;
      SCOPED_TRACE(std::string(tr == TrMode::monolithic ? "monolithic " : "partitioned ") +
                   to_string(var.alg) + (reference ? " reference domain" : "") +
                   (full ? " full relations" : "") +
                   (var.order == game::StateOrder::interleaved   ? " interleaved"
                    : var.order == game::StateOrder::by_variable ? " by variable"
                                                                 : "") +
                   (var.restrict == game::HumanRestrict::simplify ? " human simplified"
                    : var.restrict == game::HumanRestrict::none   ? " human unrestricted"
                                                                  : ""));
      SymbolicOptions o;
      o.objective = obj;
      o.tr = tr;
      o.algorithm = var.alg;
      o.domain = var.domain;
      o.relations = var.form;
      o.order = var.order;
      o.human_restrict = var.restrict;
      auto sym = solve_symbolic(s.arena, *s.dfa, s.view.props, o);
      EXPECT_EQ(sym->initial_value(), ex->initial_value());
      if (reference) {
        if (ref_iters) {
          EXPECT_EQ(sym->iterations(), *ref_iters);
        }
        ref_iters = sym->iterations();
        out.ref_iterations = sym->iterations();
      } else if (var.alg == SymbolicAlgorithm::value_iteration) {
        EXPECT_EQ(sym->iterations(), ex->iterations());
      } else {
        if (layers) {
          EXPECT_EQ(sym->iterations(), *layers);
        }
        layers = sym->iterations();
        out.layers = sym->iterations();
      }
      if (full) {
        EXPECT_EQ(sym->stats().at("relation_groups"), 1u);
      } else {
        EXPECT_GE(sym->stats().at("relation_groups"), 1u);
      }
      EXPECT_EQ(sym->engine_stats().product_states.value(), pg.graph.num_states());
      std::set<std::uint32_t> game_states(pg.game_state.begin(), pg.game_state.end());
      EXPECT_EQ(sym->engine_stats().reachable_states.value(), game_states.size());
      out.bool_vars = sym->engine_stats().bool_vars.value();
      std::uint32_t bad = 0;
      for (std::uint32_t p = 0; p < pg.graph.num_states() && bad < 5; ++p) {
        const auto st = state_of(*s.game, pg.game_state[p]);
        const std::uint32_t z = pg.dfa_state[p];
        const dd::Value ve = ex->value(st, z), vs = sym->value(st, z);
        if (ve != vs) {
          ++bad;
          ADD_FAILURE() << "value differs at product state " << p << ": explicit " << ve
                        << " symbolic " << vs;
        }
        // With an early stop (qualitative) the reference domain may know fewer strategies.
        if (compare_ops && !(reference && obj == Objective::qual)) {
          const auto oe = ex->optimal_ops(st, z), os = sym->optimal_ops(st, z);
          if (oe != os) {
            ++bad;
            ADD_FAILURE() << "optimal operators differ at product state " << p;
          }
        }
      }
      const CheckResult cr = check_solution(CheckGame{*s.game, s.view}, *sym);
      EXPECT_TRUE(cr.ok) << cr.message;
    }
  }
  compare_explicit_variants(s, obj, *ex, ref_iters);
  return out;
}

}  // namespace quasar::synth::symtest
