// Explanations of a lost game (see explain.hpp).
#include "play/explain.hpp"

#include <functional>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "common/checked.hpp"
#include "common/error.hpp"

namespace quasar::play {
namespace {

using game::GameGraph;
using game::kNoMove;
using game::ProductGame;
using Set = std::vector<std::uint8_t>;
constexpr std::uint32_t kUnranked = std::numeric_limits<std::uint32_t>::max();

/// The state each choice belongs to.
std::vector<std::uint32_t> choice_owner(const GameGraph& g) {
  std::vector<std::uint32_t> owner(g.num_choices());
  for (std::uint32_t s = 0; s < g.num_states(); ++s)
    for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c) owner[c] = s;
  return owner;
}

/// Reverse edges (game::ReverseEdges): for each target state, the choices with a response
/// into it (once per response), restricted to the responses `keep` accepts.
using Reverse = game::ReverseEdges;
template <class Keep>
Reverse reverse(const GameGraph& g, Keep keep) {
  return game::reverse_edges(g, keep);
}

/// The pass response of a choice, or -1 (the pass, when there is one, comes first).
std::int64_t pass_of(const GameGraph& g, std::uint32_t c) {
  const std::uint32_t r = g.resp_begin[c];
  return r < g.resp_begin[c + 1] && g.resp_op[r] == kNoMove ? std::int64_t(r) : -1;
}

/// The min-max winning states: the robot's attractor to the accepting states.
Set winning_set(const ProductGame& p, const std::vector<std::uint32_t>& owner,
                const Deadline& deadline) {
  const GameGraph& g = p.graph;
  const Reverse rv = reverse(g, [](std::uint32_t, std::uint32_t) { return true; });
  std::vector<std::uint32_t> left(g.num_choices());
  for (std::uint32_t c = 0; c < g.num_choices(); ++c)
    left[c] = g.resp_begin[c + 1] - g.resp_begin[c];
  Set win(g.num_states(), 0);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t s = 0; s < g.num_states(); ++s)
    if (p.accepting[s]) win[s] = 1, queue.push_back(s);
  for (std::size_t i = 0; i < queue.size(); ++i) {
    if ((i & 0xfff) == 0) deadline.check("explanation");
    for (std::uint32_t c : rv.choices_into(queue[i]))
      if (--left[c] == 0 && !win[owner[c]]) win[owner[c]] = 1, queue.push_back(owner[c]);
  }
  return win;
}

/// W_0 (prev == nullptr): the states from which the robot finishes if the human always
/// passes. W_{k+1} (prev = W_k): the pass keeps the bound, a human move must lead into W_k.
Set pass_layer(const ProductGame& p, const std::vector<std::uint32_t>& owner,
               const Reverse& pass_rev, const Set* prev) {
  const GameGraph& g = p.graph;
  std::vector<std::uint8_t> eligible(g.num_choices(), 0);
  Set in(g.num_states(), 0);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t s = 0; s < g.num_states(); ++s)
    if (p.accepting[s]) in[s] = 1, queue.push_back(s);
  for (std::uint32_t c = 0; c < g.num_choices(); ++c) {
    const std::int64_t pass = pass_of(g, c);
    if (!prev) {
      eligible[c] = pass >= 0;
      continue;
    }
    bool ok = g.resp_begin[c] < g.resp_begin[c + 1];
    for (std::uint32_t r = g.resp_begin[c]; ok && r < g.resp_begin[c + 1]; ++r)
      ok = std::int64_t(r) == pass || (*prev)[g.resp_target[r]];
    eligible[c] = ok;
    // Without a pass the human must move: the choice alone decides.
    if (ok && pass < 0 && !in[owner[c]]) in[owner[c]] = 1, queue.push_back(owner[c]);
  }
  for (std::size_t i = 0; i < queue.size(); ++i)
    for (std::uint32_t c : pass_rev.choices_into(queue[i]))
      if (eligible[c] && !in[owner[c]]) in[owner[c]] = 1, queue.push_back(owner[c]);
  return in;
}

/// The robot's cheapest finish when the human always passes (kInf: none), by Dijkstra
/// backwards over the pass responses.
std::vector<dd::Value> pass_cost(const ProductGame& p, const std::vector<std::uint32_t>& owner,
                                 const Reverse& pass_rev) {
  const GameGraph& g = p.graph;
  std::vector<dd::Value> dist(g.num_states(), dd::kInf);
  using Item = std::pair<dd::Value, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  for (std::uint32_t s = 0; s < g.num_states(); ++s)
    if (p.accepting[s]) dist[s] = 0, pq.push({0, s});
  while (!pq.empty()) {
    const auto [d, q] = pq.top();
    pq.pop();
    if (d != dist[q]) continue;
    for (std::uint32_t c : pass_rev.choices_into(q)) {
      const dd::Value nd = add_saturating(d, std::max<std::int64_t>(0, g.choice_cost[c]));
      if (nd < dist[owner[c]]) dist[owner[c]] = nd, pq.push({nd, owner[c]});
    }
  }
  return dist;
}

/// What the witness needs per product state.
struct Analysis {
  ProductGame product;
  std::vector<std::uint32_t> owner;
  Set win, alive;
  std::vector<dd::Value> finish;    ///< pass_cost
  std::vector<std::uint32_t> rank;  ///< steps the robot can keep a losing state alive
};

/// The human's responses in the witness: the pass if it keeps the robot losing, else every
/// move that does.
bool allowed(const Analysis& a, std::uint32_t c, std::uint32_t r) {
  const GameGraph& g = a.product.graph;
  if (a.win[a.owner[c]] || a.win[g.resp_target[r]]) return false;
  const std::int64_t pass = pass_of(g, c);
  const bool pass_counters = pass >= 0 && !a.win[g.resp_target[std::size_t(pass)]];
  return pass_counters ? std::int64_t(r) == pass : std::int64_t(r) != pass;
}

/// rank = 0 at dead losing states; else 1 + max over robot choices of the min over the
/// allowed responses (the human attractor to the dead states, in layers; kUnranked: the
/// robot keeps the task alive forever).
void compute_ranks(Analysis& a, const Deadline& deadline) {
  const GameGraph& g = a.product.graph;
  const Reverse rv = reverse(g, [&](std::uint32_t c, std::uint32_t r) { return allowed(a, c, r); });
  a.rank.assign(g.num_states(), kUnranked);
  std::vector<std::uint32_t> pending(g.num_states(), 0);
  std::vector<std::uint8_t> done(g.num_choices(), 0);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t s = 0; s < g.num_states(); ++s) {
    for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
      pending[s] += g.resp_begin[c] < g.resp_begin[c + 1];
    if (!a.win[s] && !a.alive[s]) a.rank[s] = 0, queue.push_back(s);
  }
  // BFS order = nondecreasing rank: the first target that reaches a choice is its min, the
  // last choice of a state is its max.
  for (std::size_t i = 0; i < queue.size(); ++i) {
    if ((i & 0xfff) == 0) deadline.check("explanation");
    const std::uint32_t q = queue[i];
    for (std::uint32_t c : rv.choices_into(q)) {
      if (done[c]) continue;
      done[c] = 1;
      const std::uint32_t s = a.owner[c];
      if (a.rank[s] == kUnranked && --pending[s] == 0)
        a.rank[s] = a.rank[q] + 1, queue.push_back(s);
    }
  }
}

Analysis analyze(const game::ExplicitGame& game, const game::DfaView& dfa,
                 const Deadline& deadline) {
  Analysis a;
  game::ExploreOptions eo;
  eo.deadline = deadline;
  a.product = game::build_product(game, dfa, eo);
  const GameGraph& g = a.product.graph;
  a.owner = choice_owner(g);
  a.win = winning_set(a.product, a.owner, deadline);
  const Reverse pass_rev = reverse(
      g, [&](std::uint32_t c, std::uint32_t r) { return std::int64_t(r) == pass_of(g, c); });
  a.alive = pass_layer(a.product, a.owner, pass_rev, nullptr);
  a.finish = pass_cost(a.product, a.owner, pass_rev);
  compute_ranks(a, deadline);
  return a;
}

/// The response the witness human plays to choice c: the allowed one of lowest rank.
std::uint32_t human_reply(const Analysis& a, std::uint32_t c) {
  const GameGraph& g = a.product.graph;
  std::int64_t best = -1;
  for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r)
    if (allowed(a, c, r) &&
        (best < 0 || a.rank[g.resp_target[r]] < a.rank[g.resp_target[std::size_t(best)]]))
      best = r;
  if (best < 0) throw Error(ErrorKind::internal, "explanation: a losing choice has no counter");
  return std::uint32_t(best);
}

/// The robot's best effort at losing state s: its plan for a passing human (the cheapest
/// finish if the human passed from now on), then a choice the human's reply cannot kill at
/// once, then the first. Putting "alive after the reply" first, or maximizing the time
/// alive, makes the robot dawdle (carry a box back and forth) while the human passes; this
/// robot heads for the goal and the human has to stop it. -1: no choice.
std::int64_t robot_choice(const Analysis& a, std::uint32_t s) {
  const GameGraph& g = a.product.graph;
  std::int64_t best = -1;
  bool best_alive = false;
  dd::Value best_cost = dd::kInf;
  for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c) {
    if (g.resp_begin[c] == g.resp_begin[c + 1]) continue;
    const bool alive = a.rank[g.resp_target[human_reply(a, c)]] > 0;
    const std::int64_t pass = pass_of(g, c);
    const dd::Value cost = pass < 0 ? dd::kInf
                                    : add_saturating(std::max<std::int64_t>(0, g.choice_cost[c]),
                                                     a.finish[g.resp_target[std::size_t(pass)]]);
    if (best < 0 || cost < best_cost || (cost == best_cost && alive && !best_alive))
      best = c, best_alive = alive, best_cost = cost;
  }
  return best;
}

}  // namespace

Witness explain_witness(const game::ExplicitGame& game, const game::DfaView& dfa,
                        std::uint32_t max_steps, const Deadline& deadline) {
  const Analysis a = analyze(game, dfa, deadline);
  const ProductGame& p = a.product;
  const GameGraph& g = p.graph;
  auto state = [&](std::uint32_t q) { return PlayState{p.game_state[q], p.dfa_state[q]}; };
  Witness w;
  std::uint32_t cur = g.initial;
  if (a.win[cur])
    throw Error(ErrorKind::usage, "explanation: the robot wins from the initial state");
  w.initial = state(cur);
  w.initial_dead = !a.alive[cur];
  if (w.initial_dead) {
    w.dead_step = 0;
    w.end = "dead";
    return w;
  }
  std::unordered_map<std::uint32_t, std::uint32_t> seen{{cur, 0}};
  while (true) {
    if (w.steps.size() >= max_steps) {
      w.end = "max_steps";
      return w;
    }
    const std::int64_t c = robot_choice(a, cur);
    if (c < 0) throw Error(ErrorKind::internal, "explanation: an alive state has no choice");
    const std::uint32_t r = human_reply(a, std::uint32_t(c));
    const std::uint32_t next = g.resp_target[r];
    const std::int64_t pass = pass_of(g, std::uint32_t(c));
    WitnessStep st;
    st.before = state(cur);
    st.robot_op = g.choice_op[std::size_t(c)];
    st.cost = g.choice_cost[std::size_t(c)];
    st.human_op = g.resp_op[r];
    st.after = state(next);
    st.matters = st.human_op != kNoMove && pass >= 0 && a.win[g.resp_target[std::size_t(pass)]];
    st.dead_after = !a.alive[next];
    w.steps.push_back(st);
    const auto step_no = std::uint32_t(w.steps.size());
    if (st.matters) w.moves_that_matter.push_back(step_no);
    if (st.dead_after) {
      w.dead_step = step_no;
      w.end = "dead";
      return w;
    }
    if (auto it = seen.find(next); it != seen.end()) {
      w.end = "loop";
      w.loop_to = it->second;
      return w;
    }
    seen.emplace(next, step_no);
    cur = next;
  }
}

BoundAnswer largest_realizable_bound(const game::ExplicitGame& unbounded, const game::DfaView& dfa,
                                     std::optional<std::uint32_t> below, const Deadline& deadline) {
  game::ExploreOptions eo;
  eo.deadline = deadline;
  const ProductGame p = game::build_product(unbounded, dfa, eo);
  const GameGraph& g = p.graph;
  const auto owner = choice_owner(g);
  const Reverse pass_rev = reverse(
      g, [&](std::uint32_t c, std::uint32_t r) { return std::int64_t(r) == pass_of(g, c); });
  BoundAnswer out;
  Set prev = pass_layer(p, owner, pass_rev, nullptr);
  out.layers = 1;
  if (!prev[g.initial] || (below && *below == 0)) return out;  // none
  out.kind = BoundAnswer::Kind::finite;
  for (std::uint32_t k = 0;; ++k) {
    deadline.check("explanation");
    out.k = k;
    if (below && k + 1 >= *below) return out;
    Set next = pass_layer(p, owner, pass_rev, &prev);
    ++out.layers;
    if (!next[g.initial]) return out;
    if (next == prev) {
      out.kind = BoundAnswer::Kind::every;
      return out;
    }
    prev = std::move(next);
  }
}

std::string format_witness(const game::Arena& arena, const game::ExplicitGame& game,
                           const Witness& w) {
  std::ostringstream os;
  auto where = [&](const PlayState& s) {
    return format_state(arena, game, s.game_state) + " (DFA " + std::to_string(s.dfa_state) + ")";
  };
  os << "  0: " << where(w.initial) << "\n";
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    const WitnessStep& s = w.steps[i];
    os << "  " << i + 1 << ": robot " << format_op(arena, s.robot_op) << ", human "
       << (s.human_op == game::kNoMove ? std::string("passes") : format_op(arena, s.human_op))
       << (s.matters ? "  [matters: had the human passed, the robot would win]" : "") << "\n"
       << "     -> " << where(s.after) << "\n";
  }
  if (w.end == "dead") {
    const PlayState& at = w.steps.empty() ? w.initial : w.steps.back().after;
    os << "  the task is dead "
       << (w.steps.empty() ? std::string("from the start")
                           : "after step " + std::to_string(*w.dead_step))
       << ": from " << where(at)
       << " the robot cannot finish even if the human passes from now on\n";
  } else if (w.end == "loop") {
    os << "  -> back to position " << w.loop_to
       << ": the human can repeat this loop forever, the task is never completed\n";
  } else {
    os << "  -> (shown up to " << w.steps.size() << " steps)\n";
  }
  return os.str();
}

}  // namespace quasar::play
