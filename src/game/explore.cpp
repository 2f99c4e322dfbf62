// Forward exploration of an arena's game into CSR arrays (explicit_game.hpp).
#include <algorithm>
#include <optional>

#include "common/error.hpp"
#include "game/compiled_ops.hpp"
#include "game/explicit_game.hpp"
#include "game/parallel.hpp"
#include "game/symmetry.hpp"

namespace quasar::game {

namespace {

constexpr std::uint32_t kAbsent = detail::StateStore::kAbsent;

/// The successors of a run of consecutive states, computed without touching the store
/// (phase A, one per thread): choices and responses in explore()'s order, and every state
/// to intern, in the order the one-thread loop interns them — its id when the store already
/// had it, else kAbsent and its key in `keys`. Phase B interns them in that order, so the
/// numbering is the same for every thread count.
struct Expanded {
  std::vector<std::uint32_t> state_end;  ///< per state: end of its choices in choice_op
  std::vector<std::uint32_t> human_end;  ///< per state: end of its ops in human_op
  std::vector<std::uint32_t> human_op;   ///< alternating: the human's moves at the state
  std::vector<std::uint32_t> choice_op;
  std::vector<std::uint32_t> resp_end;  ///< per choice: end of its human responses in resp_op
  std::vector<std::uint32_t> resp_op;
  std::vector<std::uint32_t> found;
  std::vector<std::uint64_t> keys;
  void clear() {  // keeps the capacity for the next block
    for (auto* v : {&state_end, &human_end, &human_op, &choice_op, &resp_end, &resp_op, &found})
      v->clear();
    keys.clear();
  }
};

/// The exploration's fixed parts: the compiled operators and the state layout.
struct ExploreContext {
  const Arena& arena;
  const pddl::Task& task;
  const detail::Layout& layout;
  const detail::CompiledOps& robot;
  const detail::CompiledOps& human;
  const detail::StateStore& store;
  const ExploreOptions& options;
  std::uint32_t W, kvar, k_word;
  std::uint64_t k_one;
  bool bounded;

  /// Phase A for states [first, last).
  void expand(std::uint32_t first, std::uint32_t last, Expanded& x) const {
    std::vector<std::uint64_t> s(W), t(W), u(W);
    std::vector<std::uint32_t> robot_app, human_app, seq_app;
    auto emit = [&](const std::uint64_t* key) {
      const std::uint32_t id = store.find(key);
      x.found.push_back(id);
      if (id == kAbsent) x.keys.insert(x.keys.end(), key, key + W);
    };
    for (std::uint32_t id = first; id < last; ++id) {
      if (((id - first) & 63u) == 0) options.deadline.check("game exploration");
      std::copy_n(store.key(id), W, s.begin());
      const bool human_may_move = !bounded || layout.get(s.data(), kvar) > 0;
      robot_app.clear();
      robot.applicable_packed(s.data(), robot_app);
      human_app.clear();
      if (human_may_move && arena.turns != TurnModel::sequential)
        human.applicable_packed(s.data(), human_app);
      if (arena.turns == TurnModel::alternating && !robot_app.empty()) {
        // The human acts instead of the robot, on s itself: the same targets under every
        // robot choice. (Interventions hang off robot choices: none at a robot dead end.)
        for (std::uint32_t h : human_app) {
          human.apply_packed(h, s.data(), u.data());
          u[k_word] -= k_one;
          emit(u.data());
          x.human_op.push_back(h);
        }
      }
      for (std::uint32_t a : robot_app) {
        robot.apply_packed(a, s.data(), t.data());
        x.choice_op.push_back(a);
        emit(t.data());  // pass
        if (arena.turns == TurnModel::reactive) {
          for (std::uint32_t h : human_app) {
            if (!human.holds_packed(h, t.data())) continue;
            human.apply_packed(h, t.data(), u.data());
            if (bounded) u[k_word] -= k_one;
            emit(u.data());
            x.resp_op.push_back(h);
          }
        } else if (arena.turns == TurnModel::sequential && human_may_move) {
          seq_app.clear();
          human.applicable_packed(t.data(), seq_app);
          for (std::uint32_t h : seq_app) {
            human.apply_packed(h, t.data(), u.data());
            if (bounded) u[k_word] -= k_one;
            emit(u.data());
            x.resp_op.push_back(h);
          }
        }
        x.resp_end.push_back(static_cast<std::uint32_t>(x.resp_op.size()));
      }
      x.state_end.push_back(static_cast<std::uint32_t>(x.choice_op.size()));
      x.human_end.push_back(static_cast<std::uint32_t>(x.human_op.size()));
    }
  }
};

}  // namespace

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
  const ExploreContext ctx{arena,   task, layout, robot,  human, store,
                           options, W,    kvar,   k_word, k_one, bounded};

  ExplicitGame game;
  game.num_vars = nv;
  GameGraph& g = game.graph;

  std::vector<std::uint32_t> init = arena.initial_state();
  for (std::uint32_t v = 0; v < nv; ++v)
    if (init[v] >= domain[v]) throw Error(ErrorKind::internal, "task: initial value out of range");
  bool inserted = false;
  std::optional<PackedCanonizer> canon;  // the quotient: every state as its representative
  if (options.symmetry) canon.emplace(*options.symmetry, layout);
  std::vector<std::uint64_t> rep(W);
  auto intern = [&](const std::uint64_t* key) {
    if (canon) key = (canon->canonicalize(key, rep.data()), rep.data());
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
  std::vector<std::uint64_t> s(W);
  layout.pack(init, s.data());
  g.initial = intern(s.data());
  if (options.progress) options.progress->phase("explore");

  const unsigned threads = std::max(1u, options.threads);
  std::vector<Expanded> runs(threads);
  std::vector<std::uint32_t> human_targets;
  for (std::uint32_t id = 0; id < store.size();) {
    options.deadline.check("game exploration");
    if (g.resp_target.size() > 0xf0000000ull)
      throw Error(ErrorKind::memory_limit, "too many game edges for 32-bit indices");
    if (options.progress) options.progress->step(id, 0);
    // A block of the queue: phase A in parallel, then phase B (interning) in order.
    const std::uint32_t last = id + std::min<std::uint32_t>(store.size() - id, 256 * threads);
    // Every run is cleared: a block smaller than the thread count leaves some unused.
    for (Expanded& x : runs) x.clear();
    detail::parallel_runs(threads, last - id, [&](std::size_t r, std::size_t b, std::size_t e) {
      ctx.expand(id + static_cast<std::uint32_t>(b), id + static_cast<std::uint32_t>(e), runs[r]);
    });
    for (const Expanded& x : runs) {
      std::size_t ev = 0, key = 0, choice = 0, resp = 0, hop = 0;
      auto next = [&] {
        const std::uint32_t f = x.found[ev++];
        if (f != kAbsent) return f;
        const std::uint32_t t = intern(&x.keys[key]);
        key += W;
        return t;
      };
      for (std::size_t i = 0; i < x.state_end.size(); ++i, ++id) {
        g.choice_begin.push_back(static_cast<std::uint32_t>(g.choice_op.size()));
        human_targets.clear();
        const std::size_t hop_begin = hop;
        for (; hop < x.human_end[i]; ++hop) human_targets.push_back(next());
        for (; choice < x.state_end[i]; ++choice) {
          const std::uint32_t a = x.choice_op[choice];
          g.choice_op.push_back(a);
          g.choice_cost.push_back(task.operators[a].cost);
          g.resp_begin.push_back(static_cast<std::uint32_t>(g.resp_target.size()));
          g.resp_target.push_back(next());  // pass
          g.resp_op.push_back(kNoMove);
          if (arena.turns == TurnModel::alternating) {
            g.resp_target.insert(g.resp_target.end(), human_targets.begin(), human_targets.end());
            g.resp_op.insert(g.resp_op.end(), x.human_op.begin() + hop_begin,
                             x.human_op.begin() + hop);
          }
          for (; resp < x.resp_end[choice]; ++resp) {
            g.resp_target.push_back(next());
            g.resp_op.push_back(x.resp_op[resp]);
          }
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
