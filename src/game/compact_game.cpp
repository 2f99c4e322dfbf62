// Compact explicit game (see compact_game.hpp).
#include "game/compact_game.hpp"

#include <algorithm>
#include <string>

#include "common/error.hpp"
#include "game/compiled_ops.hpp"
#include "game/parallel.hpp"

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

constexpr std::uint32_t kAbsent = detail::StateStore::kAbsent;

/// Phase A of a block of the queue (one per thread, the store only read): per state its
/// robot choices and target keys, the human's moves at it (reactive) and, for every base
/// whose human list the store did not have yet, that list's moves and target keys (deduped
/// within the run). Phase B (Explorer::expand) replays the one-thread loop with these, so
/// the numbering is the same for every thread count.
struct Prepared {
  struct Targets {
    std::vector<std::uint32_t> found;  ///< id when stored, else kAbsent (key in keys)
    std::vector<std::uint64_t> keys;
  };
  std::vector<std::uint32_t> state_end;  ///< per state: end of its choices in choice_op
  std::vector<std::uint32_t> choice_op;
  std::vector<std::uint32_t> s_ops_end;  ///< per state: end of its human moves in s_ops
  std::vector<std::uint32_t> s_ops;
  std::vector<std::uint32_t> choice_human;  ///< per choice: its base's entry in human, or kNone
  std::vector<std::uint32_t> state_human;   ///< per state (alternating): entry, or kNone
  Targets targets;                          ///< the choices' pass targets, in order
  /// Human lists: per entry the ops [op_begin[e], op_begin[e+1]) and their targets.
  std::vector<std::uint32_t> op_begin{0};
  std::vector<std::uint32_t> ops;
  std::vector<std::uint32_t> human_found;
  std::vector<std::uint64_t> human_keys;
  std::vector<std::size_t> human_key_begin;  ///< per entry: its first key in human_keys
  void clear() {
    for (auto* v : {&state_end, &choice_op, &s_ops_end, &s_ops, &choice_human, &state_human, &ops,
                    &human_found, &targets.found})
      v->clear();
    targets.keys.clear();
    human_keys.clear();
    human_key_begin.clear();
    op_begin.assign(1, 0);
  }
};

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
  std::vector<std::uint64_t> s;
  std::vector<std::uint8_t> in_s;  // marks the human ops of s
  const Prepared* prep = nullptr;  // phase A's output for the states being expanded
  std::size_t prep_state = 0, target_ev = 0, target_key = 0;  // phase B's cursors in *prep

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
  void human_ops_at(const std::uint64_t* bkey, std::vector<std::uint32_t>& out) const {
    out.clear();
    if (!bounded || layout.get(bkey, kvar) > 0) human.applicable_packed(bkey, out);
  }
  /// Interns the next target of `t` (phase A's id, or its key when it was new then).
  std::uint32_t next_target(const std::vector<std::uint32_t>& found,
                            const std::vector<std::uint64_t>& keys, std::size_t ev,
                            std::size_t& key) {
    if (found[ev] != kAbsent) return found[ev];
    const std::uint32_t id = intern(&keys[key]);
    key += words;
    return id;
  }
  /// H(b) from phase A's entry (kNone: the store had it already).
  void ensure_human(std::uint32_t base_state, std::uint32_t entry) {
    if (g.human_begin[base_state] != kNone) return;
    if (entry == kNone)
      throw Error(ErrorKind::internal, "compact game: a human list was not prepared");
    const Prepared& p = *prep;
    const auto begin = static_cast<std::uint32_t>(g.human_target.size());
    std::size_t key = p.human_key_begin[entry];
    for (std::uint32_t j = p.op_begin[entry]; j < p.op_begin[entry + 1]; ++j) {
      g.human_target.push_back(next_target(p.human_found, p.human_keys, j, key));
      g.human_op.push_back(p.ops[j]);
    }
    g.human_begin[base_state] = begin;
    g.human_end[base_state] = static_cast<std::uint32_t>(g.human_target.size());
  }
  /// The human responses after robot choice a (target tid) that are reached.
  void respond(std::uint32_t tid, std::uint32_t entry) {
    ensure_human(tid, entry);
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
  /// Phase A's human list of the base with key `bkey`, as a new entry of `p`.
  std::uint32_t prepare_human(const std::uint64_t* bkey, Prepared& p,
                              std::vector<std::uint32_t>& ops,
                              std::vector<std::uint64_t>& v) const {
    human_ops_at(bkey, ops);
    const auto entry = static_cast<std::uint32_t>(p.op_begin.size() - 1);
    p.human_key_begin.push_back(p.human_keys.size());
    for (std::uint32_t h : ops) {
      human.apply_packed(h, bkey, v.data());
      v[k_word] -= k_one;
      const std::uint32_t id = store.find(v.data());
      p.human_found.push_back(id);
      if (id == kAbsent) p.human_keys.insert(p.human_keys.end(), v.begin(), v.end());
      p.ops.push_back(h);
    }
    p.op_begin.push_back(static_cast<std::uint32_t>(p.ops.size()));
    return entry;
  }
  /// Phase A for the states ids[0..n): only reads the store and the game.
  void prepare(const std::uint32_t* ids, std::size_t n, Prepared& p) const {
    std::vector<std::uint64_t> sk(words), tk(words), v(words);
    std::vector<std::uint32_t> app, ops;
    detail::StateStore seen(layout);  // bases prepared in this run, and their entries
    std::vector<std::uint32_t> seen_entry;
    for (std::size_t i = 0; i < n; ++i) {
      if ((i & 63u) == 0) options.deadline.check("game exploration");
      const std::uint32_t sid = ids[i];
      std::copy_n(store.key(sid), words, sk.begin());
      app.clear();
      robot.applicable_packed(sk.data(), app);
      if (g.turns == TurnModel::reactive) {
        human_ops_at(sk.data(), ops);
        p.s_ops.insert(p.s_ops.end(), ops.begin(), ops.end());
      }
      p.s_ops_end.push_back(static_cast<std::uint32_t>(p.s_ops.size()));
      const bool alternating = g.turns == TurnModel::alternating;
      p.state_human.push_back(alternating && !app.empty() && g.human_begin[sid] == kNone
                                  ? prepare_human(sk.data(), p, ops, v)
                                  : kNone);
      for (std::uint32_t a : app) {
        robot.apply_packed(a, sk.data(), tk.data());
        p.choice_op.push_back(a);
        const std::uint32_t tid = store.find(tk.data());
        p.targets.found.push_back(tid);
        if (tid == kAbsent) p.targets.keys.insert(p.targets.keys.end(), tk.begin(), tk.end());
        std::uint32_t entry = kNone;
        if (!alternating && (tid == kAbsent || g.human_begin[tid] == kNone)) {
          bool fresh = false;
          const std::uint32_t local = seen.intern(tk.data(), fresh);
          if (fresh) seen_entry.push_back(prepare_human(tk.data(), p, ops, v));
          entry = seen_entry[local];
        }
        p.choice_human.push_back(entry);
      }
      p.state_end.push_back(static_cast<std::uint32_t>(p.choice_op.size()));
    }
  }
  /// The robot's choices at sid and their responses (phase B, in queue order).
  void expand(std::uint32_t sid) {
    const Prepared& p = *prep;
    const std::size_t i = prep_state++;
    const auto first = static_cast<std::uint32_t>(g.choice_op.size());
    const std::uint32_t c0 = i == 0 ? 0 : p.state_end[i - 1], c1 = p.state_end[i];
    const std::uint32_t h0 = i == 0 ? 0 : p.s_ops_end[i - 1], h1 = p.s_ops_end[i];
    for (std::uint32_t j = h0; j < h1; ++j) in_s[p.s_ops[j]] = 1;
    if (g.turns == TurnModel::alternating && c1 > c0) {
      ensure_human(sid, p.state_human[i]);
      for (std::uint32_t y : g.human(sid)) reach(y);
    }
    for (std::uint32_t c = c0; c < c1; ++c) {
      const std::uint32_t a = p.choice_op[c];
      const std::uint32_t tid =
          next_target(p.targets.found, p.targets.keys, target_ev++, target_key);
      reach(tid);
      g.choice_op.push_back(a);
      g.choice_cost.push_back(task.operators[a].cost);
      g.choice_state.push_back(sid);
      g.target.push_back(tid);
      if (g.turns != TurnModel::alternating) respond(tid, p.choice_human[c]);
      g.excl_begin.push_back(static_cast<std::uint32_t>(g.excl_pos.size()));
    }
    for (std::uint32_t j = h0; j < h1; ++j) in_s[p.s_ops[j]] = 0;
    g.choice_begin[sid] = first;
    g.choice_end[sid] = static_cast<std::uint32_t>(g.choice_op.size());
  }
  void run(const std::vector<std::uint32_t>& init) {
    layout.pack(init, s.data());
    g.initial = intern(s.data());
    reach(g.initial);
    if (options.progress) options.progress->phase("explore (compact)");
    g.excl_begin.push_back(0);
    const unsigned threads = std::max(1u, options.threads);
    std::vector<Prepared> preps(threads);
    for (std::size_t qi = 0; qi < queue.size();) {
      options.deadline.check("game exploration");
      if (g.human_target.size() > 0xf0000000ull || g.excl_pos.size() > 0xf0000000ull)
        throw Error(ErrorKind::memory_limit, "too many game edges for 32-bit indices");
      if (options.progress) options.progress->step(qi, 0);
      // A block of the queue: phase A in parallel, then phase B in queue order.
      const std::size_t n = std::min<std::size_t>(queue.size() - qi, 256 * threads);
      // Every run is cleared: a block smaller than the thread count leaves some unused.
      for (Prepared& p : preps) p.clear();
      detail::parallel_runs(threads, n, [&](std::size_t r, std::size_t b, std::size_t e) {
        prepare(queue.data() + qi + b, e - b, preps[r]);
      });
      for (const Prepared& p : preps) {
        prep = &p;
        prep_state = target_ev = target_key = 0;
        for (std::size_t i = 0; i < p.state_end.size(); ++i) expand(queue[qi++]);
      }
      prep = nullptr;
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
