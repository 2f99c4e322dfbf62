// Compact explicit game (see compact_game.hpp).
#include "game/compact_game.hpp"

#include <algorithm>
#include <string>

#include "common/error.hpp"
#include "game/compiled_ops.hpp"

namespace quasar::game {

CompactGame::CompactGame() = default;
CompactGame::~CompactGame() = default;
CompactGame::CompactGame(CompactGame&&) noexcept = default;
CompactGame& CompactGame::operator=(CompactGame&&) noexcept = default;

std::uint64_t CompactGame::num_responses(std::uint32_t c) const {
  const std::uint32_t base_state = base(c);
  return 1 + (human_end[base_state] - human_begin[base_state]) -
         (excl_begin[c + 1] - excl_begin[c]);
}

std::uint64_t CompactGame::num_edges() const {
  std::uint64_t n = 0;
  for (std::uint32_t c = 0; c < num_choices(); ++c) n += num_responses(c);
  return n;
}

std::uint64_t CompactGame::reference_edges() const {
  if (turns != TurnModel::alternating) return num_edges();
  std::uint64_t n = 0;  // per state: one edge per robot choice plus one per human move
  for (std::uint32_t s = 0; s < num_ids(); ++s)
    if (choice_end[s] > choice_begin[s])
      n += (choice_end[s] - choice_begin[s]) + (human_end[s] - human_begin[s]);
  return n;
}

std::uint32_t CompactGame::find(std::span<const std::uint32_t> vals) const {
  if (!store_ || vals.size() != num_vars) return kNone;
  std::vector<std::uint64_t> key(layout_->words);
  for (std::uint32_t v = 0; v < num_vars; ++v)
    if (vals[v] > layout_->mask[v]) return kNone;  // does not fit its field: never a state
  layout_->pack(vals, key.data());
  const std::uint32_t id = store_->find(key.data());
  return id == detail::StateStore::kAbsent ? kNone : id;
}

std::uint64_t CompactGame::memory_bytes() const {
  auto bytes = [](const auto& v) { return std::uint64_t(v.capacity()) * sizeof(v[0]); };
  return bytes(reachable) + bytes(state_values) + bytes(choice_begin) + bytes(choice_end) +
         bytes(human_begin) + bytes(human_end) + bytes(choice_op) + bytes(choice_cost) +
         bytes(choice_state) + bytes(target) + bytes(excl_begin) + bytes(excl_pos) +
         bytes(human_target) + bytes(human_op) + (store_ ? store_->memory_bytes() : 0);
}

namespace {

constexpr std::uint32_t kNone = CompactGame::kNone;

/// The breadth-first exploration of build_compact_game: game states interned in the store,
/// choices and human responses appended to the game in explore()'s order.
struct Explorer {
  const pddl::Task& task;
  CompactGame& g;
  const detail::Layout& layout;
  detail::StateStore& store;
  const ExploreOptions& options;
  const std::uint32_t nv, words, kvar;
  const bool bounded;
  detail::CompiledOps robot, human;
  const std::uint32_t k_word;
  const std::uint64_t k_one;
  std::vector<std::uint32_t> queue;
  std::vector<std::uint64_t> s, t, u;
  std::vector<std::uint32_t> robot_app, base_ops, s_ops;
  std::vector<std::uint8_t> in_s;  // marks the human ops of s

  Explorer(const Arena& arena, const std::vector<std::uint32_t>& domain, CompactGame& game,
           const detail::Layout& lay, detail::StateStore& st, const ExploreOptions& o)
      : task(arena.task),
        g(game),
        layout(lay),
        store(st),
        options(o),
        nv(static_cast<std::uint32_t>(domain.size())),
        words(lay.words),
        kvar(static_cast<std::uint32_t>(arena.task.variables.size())),
        bounded(arena.human_bound.has_value()),
        robot(arena.task, arena.robot_ops, domain, lay),
        human(arena.task, arena.human_ops, domain, lay),
        k_word(bounded ? lay.word[kvar] : 0),
        k_one(bounded && lay.mask[kvar] ? std::uint64_t(1) << lay.shift[kvar] : 0),
        s(words),
        t(words),
        u(words),
        in_s(arena.task.operators.size(), 0) {}

  std::uint32_t intern(const std::uint64_t* key) {
    bool inserted = false;
    const std::uint32_t id = store.intern(key, inserted);
    if (inserted) {
      g.reachable.push_back(0);
      g.state_values.resize(g.state_values.size() + nv);
      layout.unpack(key, g.state_values.data() + g.state_values.size() - nv);
      g.choice_begin.push_back(0);
      g.choice_end.push_back(0);
      g.human_begin.push_back(kNone);
      g.human_end.push_back(kNone);
    }
    return id;
  }
  void reach(std::uint32_t id) {
    if (g.reachable[id]) return;
    g.reachable[id] = 1;
    queue.push_back(id);
    if (options.max_states != 0 && queue.size() > options.max_states)
      throw Error(ErrorKind::memory_limit,
                  "game exploration exceeded " + std::to_string(options.max_states) + " states");
  }
  /// The human's operators at b (none once the bound is used up), in explore()'s order.
  void human_ops_at(const std::uint64_t* bkey, std::vector<std::uint32_t>& out) {
    out.clear();
    if (!bounded || layout.get(bkey, kvar) > 0) human.applicable_packed(bkey, out);
  }
  /// H(b) from b's key (copied: interning may move the store's keys).
  void ensure_human(std::uint32_t base_state, const std::uint64_t* base_key) {
    if (g.human_begin[base_state] != kNone) return;
    human_ops_at(base_key, base_ops);
    const auto begin = static_cast<std::uint32_t>(g.human_target.size());
    for (std::uint32_t h : base_ops) {
      human.apply_packed(h, base_key, u.data());
      u[k_word] -= k_one;
      g.human_target.push_back(intern(u.data()));
      g.human_op.push_back(h);
    }
    g.human_begin[base_state] = begin;
    g.human_end[base_state] = static_cast<std::uint32_t>(g.human_target.size());
  }
  /// The human responses after robot choice a (target tid) that are reached.
  void respond(std::uint32_t tid) {
    ensure_human(tid, t.data());
    if (g.turns == TurnModel::reactive) {
      // explore(): human operators applicable in s that still hold in t, applied to t.
      const std::uint32_t hb = g.human_begin[tid], he = g.human_end[tid];
      for (std::uint32_t i = hb; i < he; ++i) {
        if (in_s[g.human_op[i]])
          reach(g.human_target[i]);
        else
          g.excl_pos.push_back(i - hb);
      }
    } else {
      for (std::uint32_t i = g.human_begin[tid]; i < g.human_end[tid]; ++i)
        reach(g.human_target[i]);
    }
  }
  /// The robot's choices at sid and their responses.
  void expand(std::uint32_t sid) {
    std::copy_n(store.key(sid), words, s.begin());
    robot_app.clear();
    robot.applicable_packed(s.data(), robot_app);
    const auto first = static_cast<std::uint32_t>(g.choice_op.size());
    if (g.turns == TurnModel::reactive) {
      human_ops_at(s.data(), s_ops);
      for (std::uint32_t h : s_ops) in_s[h] = 1;
    }
    if (g.turns == TurnModel::alternating && !robot_app.empty()) {
      ensure_human(sid, s.data());
      for (std::uint32_t y : g.human(sid)) reach(y);
    }
    for (std::uint32_t a : robot_app) {
      robot.apply_packed(a, s.data(), t.data());
      const std::uint32_t tid = intern(t.data());
      reach(tid);
      g.choice_op.push_back(a);
      g.choice_cost.push_back(task.operators[a].cost);
      g.choice_state.push_back(sid);
      g.target.push_back(tid);
      if (g.turns != TurnModel::alternating) respond(tid);
      g.excl_begin.push_back(static_cast<std::uint32_t>(g.excl_pos.size()));
    }
    for (std::uint32_t h : s_ops) in_s[h] = 0;
    s_ops.clear();
    g.choice_begin[sid] = first;
    g.choice_end[sid] = static_cast<std::uint32_t>(g.choice_op.size());
  }
  void run(const std::vector<std::uint32_t>& init) {
    layout.pack(init, s.data());
    g.initial = intern(s.data());
    reach(g.initial);
    if (options.progress) options.progress->phase("explore (compact)");
    g.excl_begin.push_back(0);
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      // The clock every 64 states: one state of a large world can take a millisecond
      // (hundreds of operators), so 1024 overshot --timeout by seconds.
      if ((qi & 63u) == 0) options.deadline.check("game exploration");
      if ((qi & 1023u) == 0) {
        if (g.human_target.size() > 0xf0000000ull || g.excl_pos.size() > 0xf0000000ull)
          throw Error(ErrorKind::memory_limit, "too many game edges for 32-bit indices");
        if (options.progress) options.progress->step(qi, 0);
      }
      expand(queue[qi]);
    }
    // States never expanded keep an empty human list.
    for (std::uint32_t id = 0; id < g.num_ids(); ++id)
      if (g.human_begin[id] == kNone) g.human_begin[id] = g.human_end[id] = 0;
    g.num_reachable = queue.size();
  }
};

}  // namespace

CompactGame build_compact_game(const Arena& arena, const ExploreOptions& options) {
  const std::vector<std::uint32_t> domain = arena.state_domain_sizes();
  const std::uint32_t nv = static_cast<std::uint32_t>(domain.size());
  CompactGame g;
  g.turns = arena.turns;
  g.num_vars = nv;
  g.layout_ = std::make_unique<detail::Layout>(domain);
  g.store_ = std::make_unique<detail::StateStore>(*g.layout_);
  std::vector<std::uint32_t> init = arena.initial_state();
  for (std::uint32_t v = 0; v < nv; ++v)
    if (init[v] >= domain[v]) throw Error(ErrorKind::internal, "task: initial value out of range");
  Explorer(arena, domain, g, *g.layout_, *g.store_, options).run(init);
  return g;
}

}  // namespace quasar::game
