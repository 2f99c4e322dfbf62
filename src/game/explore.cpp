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

  // States are packed keys throughout (see compiled_ops.hpp); values are unpacked once per
  // new state into ExplicitGame::state_values.
  const detail::Layout layout(domain);
  const std::uint32_t W = layout.words;
  detail::CompiledOps robot(task, arena.robot_ops, domain, layout);
  detail::CompiledOps human(task, arena.human_ops, domain, layout);
  detail::StateStore store(layout);
  // Decrementing k is subtracting one at its field (only done while k > 0).
  const std::uint32_t k_word = bounded ? layout.word[kvar] : 0;
  const std::uint64_t k_one =
      bounded && layout.mask[kvar] ? std::uint64_t(1) << layout.shift[kvar] : 0;

  ExplicitGame game;
  game.num_vars = nv;
  GameGraph& g = game.graph;

  std::vector<std::uint32_t> init = arena.initial_state();
  for (std::uint32_t v = 0; v < nv; ++v)
    if (init[v] >= domain[v]) throw Error(ErrorKind::internal, "task: initial value out of range");
  bool inserted = false;
  auto intern = [&](const std::uint64_t* key) {
    std::uint32_t id = store.intern(key, inserted);
    if (inserted) {
      game.state_values.resize(game.state_values.size() + nv);
      layout.unpack(key, game.state_values.data() + game.state_values.size() - nv);
      if (options.max_states != 0 && store.size() > options.max_states)
        throw Error(ErrorKind::memory_limit,
                    "game exploration exceeded " + std::to_string(options.max_states) + " states");
    }
    return id;
  };
  std::vector<std::uint64_t> s(W), t(W), u(W);
  layout.pack(init, s.data());
  g.initial = intern(s.data());

  std::vector<std::uint32_t> robot_app, human_app, human_targets, seq_app;
  if (options.progress) options.progress->phase("explore");

  for (std::uint32_t id = 0; id < store.size(); ++id) {
    // The clock every 64 states: one state of a large world can take a millisecond
    // (hundreds of operators), so 1024 overshot --timeout by seconds.
    if ((id & 63u) == 0) options.deadline.check("game exploration");
    if ((id & 1023u) == 0) {
      if (g.resp_target.size() > 0xf0000000ull)
        throw Error(ErrorKind::memory_limit, "too many game edges for 32-bit indices");
      if (options.progress) options.progress->step(id, 0);
    }
    std::copy_n(store.key(id), W, s.begin());  // the store may grow while we intern
    g.choice_begin.push_back(static_cast<std::uint32_t>(g.choice_op.size()));
    const bool human_may_move = !bounded || layout.get(s.data(), kvar) > 0;

    robot_app.clear();
    robot.applicable_packed(s.data(), robot_app);
    human_app.clear();
    if (human_may_move && arena.turns != TurnModel::sequential)
      human.applicable_packed(s.data(), human_app);
    if (arena.turns == TurnModel::alternating && !robot_app.empty()) {
      // The human acts instead of the robot, on s itself: the same targets under every
      // robot choice. (Interventions hang off robot choices: none at a robot dead end.)
      human_targets.clear();
      for (std::uint32_t h : human_app) {
        human.apply_packed(h, s.data(), u.data());
        u[k_word] -= k_one;
        human_targets.push_back(intern(u.data()));
      }
    }

    for (std::uint32_t a : robot_app) {
      robot.apply_packed(a, s.data(), t.data());
      g.choice_op.push_back(a);
      g.choice_cost.push_back(task.operators[a].cost);
      g.resp_begin.push_back(static_cast<std::uint32_t>(g.resp_target.size()));
      g.resp_target.push_back(intern(t.data()));  // pass
      g.resp_op.push_back(kNoMove);
      switch (arena.turns) {
        case TurnModel::alternating:
          g.resp_target.insert(g.resp_target.end(), human_targets.begin(), human_targets.end());
          g.resp_op.insert(g.resp_op.end(), human_app.begin(), human_app.end());
          break;
        case TurnModel::reactive:
          for (std::uint32_t h : human_app) {
            if (!human.holds_packed(h, t.data())) continue;
            human.apply_packed(h, t.data(), u.data());
            if (bounded) u[k_word] -= k_one;
            g.resp_target.push_back(intern(u.data()));
            g.resp_op.push_back(h);
          }
          break;
        case TurnModel::sequential: {
          if (!human_may_move) break;
          seq_app.clear();
          human.applicable_packed(t.data(), seq_app);
          for (std::uint32_t h : seq_app) {
            human.apply_packed(h, t.data(), u.data());
            if (bounded) u[k_word] -= k_one;
            g.resp_target.push_back(intern(u.data()));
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
  const auto v = game.values(state);
  for (std::size_t i = 0; i < props.size(); ++i) out[i] = holds(props[i], v);
  return out;
}

}  // namespace quasar::game
