// Forward exploration of an arena's game into CSR arrays (explicit_game.hpp).
#include <algorithm>

#include "common/error.hpp"
#include "game/compiled_ops.hpp"
#include "game/explicit_game.hpp"

namespace quasar::game {

ExplicitGame explore(const Arena& arena, const ExploreOptions& options) {
  const pddl::Task& task = arena.task;
  const std::vector<std::uint32_t> domain = arena.state_domain_sizes();
  const std::uint32_t nv = static_cast<std::uint32_t>(domain.size());
  const bool bounded = arena.human_bound.has_value();
  const std::uint32_t kvar = static_cast<std::uint32_t>(task.variables.size());  // counter index

  detail::CompiledOps robot(task, arena.robot_ops, domain);
  detail::CompiledOps human(task, arena.human_ops, domain);
  detail::StateStore store(domain);

  ExplicitGame game;
  game.num_vars = nv;
  GameGraph& g = game.graph;

  std::vector<std::uint32_t> init = arena.initial_state();
  for (std::uint32_t v = 0; v < nv; ++v)
    if (init[v] >= domain[v]) throw Error(ErrorKind::internal, "task: initial value out of range");
  bool inserted = false;
  auto intern = [&](std::span<const std::uint32_t> values) {
    std::uint32_t id = store.intern(values, inserted);
    if (inserted) {
      game.state_values.insert(game.state_values.end(), values.begin(), values.end());
      if (options.max_states != 0 && store.size() > options.max_states)
        throw Error(ErrorKind::memory_limit,
                    "game exploration exceeded " + std::to_string(options.max_states) + " states");
    }
    return id;
  };
  g.initial = intern(init);

  std::vector<std::uint32_t> s(nv), t(nv), u(nv);
  std::vector<std::uint32_t> robot_app, human_app, human_targets, seq_app;
  if (options.progress) options.progress->phase("explore");

  for (std::uint32_t id = 0; id < store.size(); ++id) {
    if ((id & 1023u) == 0) {
      options.deadline.check("game exploration");
      if (g.resp_target.size() > 0xf0000000ull)
        throw Error(ErrorKind::memory_limit, "too many game edges for 32-bit indices");
      if (options.progress) options.progress->step(id, 0);
    }
    std::copy_n(game.state_values.begin() + std::ptrdiff_t(id) * nv, nv, s.begin());
    g.choice_begin.push_back(static_cast<std::uint32_t>(g.choice_op.size()));
    const bool human_may_move = !bounded || s[kvar] > 0;

    robot_app.clear();
    robot.applicable(s, robot_app);
    human_app.clear();
    if (human_may_move && arena.turns != TurnModel::sequential) human.applicable(s, human_app);
    if (arena.turns == TurnModel::alternating) {
      // The human acts instead of the robot, on s itself; the same targets under every
      // robot choice.
      human_targets.clear();
      for (std::uint32_t h : human_app) {
        human.apply(h, s, u);
        --u[kvar];
        human_targets.push_back(intern(u));
      }
    }

    for (std::uint32_t a : robot_app) {
      robot.apply(a, s, t);
      g.choice_op.push_back(a);
      g.choice_cost.push_back(task.operators[a].cost);
      g.resp_begin.push_back(static_cast<std::uint32_t>(g.resp_target.size()));
      g.resp_target.push_back(intern(t));  // pass
      g.resp_op.push_back(kNoMove);
      switch (arena.turns) {
        case TurnModel::alternating:
          for (std::size_t i = 0; i < human_app.size(); ++i) {
            g.resp_target.push_back(human_targets[i]);
            g.resp_op.push_back(human_app[i]);
          }
          break;
        case TurnModel::reactive:
          for (std::uint32_t h : human_app) {
            if (!human.holds(h, t)) continue;
            human.apply(h, t, u);
            if (bounded) --u[kvar];
            g.resp_target.push_back(intern(u));
            g.resp_op.push_back(h);
          }
          break;
        case TurnModel::sequential: {
          if (!human_may_move) break;
          seq_app.clear();
          human.applicable(t, seq_app);
          for (std::uint32_t h : seq_app) {
            human.apply(h, t, u);
            if (bounded) --u[kvar];
            g.resp_target.push_back(intern(u));
            g.resp_op.push_back(h);
          }
          break;
        }
      }
    }
  }
  g.choice_begin.push_back(static_cast<std::uint32_t>(g.choice_op.size()));
  g.resp_begin.push_back(static_cast<std::uint32_t>(g.resp_target.size()));
  return game;
}

std::uint64_t reference_edges(const GameGraph& g, TurnModel turns) {
  if (turns != TurnModel::alternating) return g.num_edges();
  std::uint64_t n = 0;
  for (std::uint32_t s = 0; s < g.num_states(); ++s) {
    std::uint32_t c0 = g.choice_begin[s], c1 = g.choice_begin[s + 1];
    if (c0 == c1) continue;
    n += (c1 - c0) + (g.resp_begin[c0 + 1] - g.resp_begin[c0] - 1);
  }
  return n;
}

std::vector<bool> label_of(const ExplicitGame& game, std::uint32_t state,
                           std::span<const Proposition> props) {
  std::vector<bool> out(props.size());
  const std::uint32_t* v = &game.state_values[std::size_t(state) * game.num_vars];
  for (std::size_t i = 0; i < props.size(); ++i) out[i] = v[props[i].var] == props[i].value;
  return out;
}

}  // namespace quasar::game
