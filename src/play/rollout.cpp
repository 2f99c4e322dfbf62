// Outcome graphs and rollouts of a strategy (see rollout.hpp).
#include "play/rollout.hpp"

#include <memory>
#include <random>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "common/checked.hpp"
#include "common/error.hpp"
#include "play/stepper.hpp"

namespace quasar::play {
namespace {

using detail::Stepper;
using detail::values_of;

/// Id of the outcome node with `key`, adding it (filled by `fill`) if new; -1 (and
/// out.truncated) when max_nodes (0 = no limit) nodes exist already.
template <class Map, class Key, class Out, class Fill>
std::int64_t intern_node(Map& ids, const Key& key, Out& out, std::uint64_t max_nodes, Fill&& fill) {
  auto it = ids.find(key);
  if (it != ids.end()) return it->second;
  if (max_nodes && out.nodes.size() >= max_nodes) {
    out.truncated = true;
    return -1;
  }
  const auto id = std::uint32_t(out.nodes.size());
  ids.emplace(key, id);
  out.nodes.emplace_back();
  fill(out.nodes.back());
  return id;
}

std::int64_t find_choice(const game::GameGraph& gr, std::uint32_t s, std::uint32_t op) {
  for (std::uint32_t c = gr.choice_begin[s]; c < gr.choice_begin[s + 1]; ++c)
    if (gr.choice_op[c] == op) return c;
  return -1;
}

}  // namespace

Outcome strategy_outcome(const game::ExplicitGame& game, const game::DfaView& dfa,
                         const synth::Solution& solution, std::uint64_t max_nodes,
                         const Deadline& deadline) {
  Outcome out;
  const auto& gr = game.graph;
  if (gr.num_states() == 0) return out;
  Stepper st(game, dfa);
  std::unordered_map<std::uint64_t, std::uint32_t> ids;
  auto node = [&](std::uint32_t s, std::uint32_t z) -> std::int64_t {
    return intern_node(ids, (std::uint64_t(s) << 32) | z, out, max_nodes, [&](Outcome::Node& n) {
      n.state = {s, z};
      n.accepting = st.accepting(z);
      n.value = solution.value(values_of(game, s), z);
    });
  };
  node(gr.initial, dfa.initial);
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    if ((i & 0xfff) == 0) deadline.check("strategy outcome");
    if (out.nodes[i].accepting) continue;
    const PlayState ps = out.nodes[i].state;
    std::vector<std::uint32_t> ops =
        solution.optimal_ops(values_of(game, ps.game_state), ps.dfa_state);
    out.nodes[i].optimal_ops = ops;
    if (ops.empty()) continue;
    const std::int64_t c = find_choice(gr, ps.game_state, ops.front());
    if (c < 0) continue;
    out.nodes[i].choice = c;
    for (std::uint32_t r = gr.resp_begin[c]; r < gr.resp_begin[c + 1]; ++r) {
      const std::uint32_t t = gr.resp_target[r];
      const std::int64_t to = node(t, st.step(ps.dfa_state, t));
      if (to >= 0) out.edges.push_back({std::uint32_t(i), std::uint32_t(to), gr.resp_op[r]});
    }
  }
  return out;
}

HumanPolicy parse_policy(const std::string& s) {
  if (s == "adversarial" || s == "adv" || s == "worst") return HumanPolicy::adversarial;
  if (s == "cooperative" || s == "coop" || s == "best") return HumanPolicy::cooperative;
  if (s == "pass" || s == "pass-always" || s == "none") return HumanPolicy::pass;
  if (s == "random") return HumanPolicy::random;
  throw Error(ErrorKind::usage,
              "unknown human policy '" + s + "' (adversarial, cooperative, pass, random)");
}

const char* to_string(HumanPolicy p) {
  switch (p) {
    case HumanPolicy::adversarial:
      return "adversarial";
    case HumanPolicy::cooperative:
      return "cooperative";
    case HumanPolicy::pass:
      return "pass";
    case HumanPolicy::random:
      return "random";
  }
  return "?";
}

Rollout rollout(const game::ExplicitGame& game, const game::DfaView& dfa,
                const synth::Solution& solution, HumanPolicy policy, std::uint64_t seed,
                std::uint32_t max_steps) {
  Rollout ro;
  const auto& gr = game.graph;
  if (gr.num_states() == 0) {
    ro.end = "empty game";
    return ro;
  }
  Stepper st(game, dfa);
  std::mt19937_64 rng(seed);
  PlayState cur{gr.initial, dfa.initial};
  ro.initial = cur;
  ro.initial_value = solution.value(values_of(game, cur.game_state), cur.dfa_state);
  std::int64_t total = 0;
  // The strategy is positional and every policy but random picks by the position alone,
  // so a position seen twice repeats forever: stop there instead of at max_steps (which
  // may be 4e9 steps of memory away).
  const bool deterministic = policy != HumanPolicy::random;
  std::unordered_map<std::uint64_t, std::size_t> seen;  // position -> the step it began
  while (true) {
    if (st.accepting(cur.dfa_state)) {
      ro.reached = true;
      ro.end = "task completed";
      break;
    }
    if (ro.steps.size() >= max_steps) {
      ro.end = "stopped after " + std::to_string(max_steps) + " steps";
      break;
    }
    if (deterministic) {
      const std::uint64_t key = (std::uint64_t(cur.game_state) << 32) | cur.dfa_state;
      const auto [it, fresh] = seen.emplace(key, ro.steps.size());
      if (!fresh) {
        ro.end = "the play cycles: step " + std::to_string(ro.steps.size() + 1) +
                 " is back at the position of step " + std::to_string(it->second + 1) +
                 " and would repeat forever";
        ro.cycled = true;
        break;
      }
    }
    const auto vals = values_of(game, cur.game_state);
    const std::vector<std::uint32_t> ops = solution.optimal_ops(vals, cur.dfa_state);
    if (ops.empty()) {
      ro.end = "no winning action here: the human can prevent the task";
      break;
    }
    const std::int64_t c = find_choice(gr, cur.game_state, ops.front());
    if (c < 0 || gr.resp_begin[c] == gr.resp_begin[c + 1]) {
      ro.end = "the strategy's action is not enabled (broken strategy)";
      break;
    }
    // Candidate responses with their successors and values.
    const std::uint32_t rb = gr.resp_begin[c], re = gr.resp_begin[c + 1];
    std::uint32_t pick = rb;
    if (policy == HumanPolicy::random) {
      pick = rb + std::uint32_t(rng() % (re - rb));
    } else if (policy == HumanPolicy::pass) {
      for (std::uint32_t r = rb; r < re; ++r)
        if (gr.resp_op[r] == game::kNoMove) {
          pick = r;
          break;
        }
    } else {
      dd::Value best = 0;
      bool first = true;
      for (std::uint32_t r = rb; r < re; ++r) {
        const std::uint32_t t = gr.resp_target[r];
        const dd::Value v = solution.value(values_of(game, t), st.step(cur.dfa_state, t));
        const bool better = policy == HumanPolicy::adversarial ? v > best : v < best;
        if (first || better) {
          best = v;
          pick = r;
          first = false;
        }
      }
    }
    RolloutStep step;
    step.before = cur;
    step.robot_op = ops.front();
    step.human_op = gr.resp_op[pick];
    step.value_before = solution.value(vals, cur.dfa_state);
    const std::uint32_t t = gr.resp_target[pick];
    step.after = {t, st.step(cur.dfa_state, t)};
    step.cost = gr.choice_cost[c];
    total = add_checked(total, step.cost, "the rollout's cost");
    step.cost_so_far = total;
    ro.steps.push_back(step);
    cur = step.after;
  }
  return ro;
}

namespace {

std::string value_text(dd::Value v) {
  return v == dd::kInf ? "inf" : std::to_string(v);
}

/// The human response a policy picks for choice c; `value_of(target)` ranks them.
template <class ValueOf>
std::uint32_t pick_response(const game::GameGraph& gr, std::uint32_t c, HumanPolicy policy,
                            std::mt19937_64& rng, ValueOf&& value_of) {
  const std::uint32_t rb = gr.resp_begin[c], re = gr.resp_begin[c + 1];
  if (policy == HumanPolicy::random) return rb + std::uint32_t(rng() % (re - rb));
  if (policy == HumanPolicy::pass) {
    for (std::uint32_t r = rb; r < re; ++r)
      if (gr.resp_op[r] == game::kNoMove) return r;
    return rb;
  }
  std::uint32_t pick = rb;
  dd::Value best = 0;
  for (std::uint32_t r = rb; r < re; ++r) {
    const dd::Value v = value_of(gr.resp_target[r]);
    const bool better = policy == HumanPolicy::adversarial ? v > best : v < best;
    if (r == rb || better) {
      best = v;
      pick = r;
    }
  }
  return pick;
}

}  // namespace

RegretOutcome regret_outcome(const game::ExplicitGame& game, const game::DfaView& dfa,
                             const synth::RegretSolution& solution, std::uint64_t max_nodes,
                             const Deadline& deadline) {
  RegretOutcome out;
  const auto& gr = game.graph;
  if (gr.num_states() == 0 || solution.report().regret == dd::kInf) return out;
  Stepper st(game, dfa);
  struct KeyHash {
    std::size_t operator()(
        const std::tuple<std::uint32_t, std::uint32_t, dd::Value, dd::Value>& k) const {
      std::uint64_t h = std::get<0>(k) * 0x9e3779b97f4a7c15ULL;
      h ^= std::get<1>(k) + (h << 6) + (h >> 2);
      h ^= std::uint64_t(std::get<2>(k)) * 0xbf58476d1ce4e5b9ULL + (h >> 7);
      h ^= std::uint64_t(std::get<3>(k)) * 0x94d049bb133111ebULL + (h >> 5);
      return std::size_t(h);
    }
  };
  std::unordered_map<std::tuple<std::uint32_t, std::uint32_t, dd::Value, dd::Value>, std::uint32_t,
                     KeyHash>
      ids;
  auto node = [&](const RegretPlayState& s) -> std::int64_t {
    const auto k = std::make_tuple(s.game_state, s.dfa_state, s.u, s.b);
    return intern_node(ids, k, out, max_nodes, [&](RegretOutcome::Node& n) {
      n.state = s;
      n.accepting = st.accepting(s.dfa_state);
      n.value = solution.value(values_of(game, s.game_state), s.dfa_state, s.u, s.b);
    });
  };
  node({gr.initial, dfa.initial, 0, dd::kInf});
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    if ((i & 0xfff) == 0) deadline.check("strategy outcome");
    if (out.nodes[i].accepting) continue;
    const RegretPlayState ps = out.nodes[i].state;
    const auto vals = values_of(game, ps.game_state);
    std::vector<std::uint32_t> ops = solution.optimal_ops(vals, ps.dfa_state, ps.u, ps.b);
    out.nodes[i].optimal_ops = ops;
    if (ops.empty()) continue;
    const std::int64_t c = find_choice(gr, ps.game_state, ops.front());
    if (c < 0) continue;
    out.nodes[i].choice = c;
    const dd::Value ba = solution.best_alternative(vals, ps.dfa_state, ps.u, ops.front());
    out.nodes[i].best_alternative = ba;
    const dd::Value u2 = ps.u + gr.choice_cost[std::size_t(c)];
    const dd::Value b2 = std::min(ps.b, ba);
    for (std::uint32_t r = gr.resp_begin[c]; r < gr.resp_begin[c + 1]; ++r) {
      const std::uint32_t t = gr.resp_target[r];
      const std::int64_t to = node({t, st.step(ps.dfa_state, t), u2, b2});
      if (to >= 0) out.edges.push_back({std::uint32_t(i), std::uint32_t(to), gr.resp_op[r]});
    }
  }
  return out;
}

RegretRollout regret_rollout(const game::ExplicitGame& game, const game::DfaView& dfa,
                             const synth::RegretSolution& solution, HumanPolicy policy,
                             std::uint64_t seed, std::uint32_t max_steps) {
  RegretRollout ro;
  const auto& gr = game.graph;
  if (gr.num_states() == 0) {
    ro.end = "empty game";
    return ro;
  }
  Stepper st(game, dfa);
  std::mt19937_64 rng(seed);
  RegretPlayState cur{gr.initial, dfa.initial, 0, dd::kInf};
  ro.initial = cur;
  auto value = [&](const RegretPlayState& s) {
    return solution.value(values_of(game, s.game_state), s.dfa_state, s.u, s.b);
  };
  ro.initial_value = value(cur);
  while (true) {
    if (st.accepting(cur.dfa_state)) {
      ro.reached = true;
      ro.final_regret = cur.u - std::min(cur.u, cur.b);
      ro.end = "task completed";
      break;
    }
    if (ro.steps.size() >= max_steps) {
      ro.end = "stopped after " + std::to_string(max_steps) + " steps";
      break;
    }
    const auto vals = values_of(game, cur.game_state);
    const std::vector<std::uint32_t> ops = solution.optimal_ops(vals, cur.dfa_state, cur.u, cur.b);
    if (ops.empty()) {
      ro.end = "no action finishes the task within the budget from here";
      break;
    }
    const std::int64_t c = find_choice(gr, cur.game_state, ops.front());
    if (c < 0 || gr.resp_begin[c] == gr.resp_begin[c + 1]) {
      ro.end = "the strategy's action is not enabled (broken strategy)";
      break;
    }
    RegretStep step;
    step.before = cur;
    step.value_before = value(cur);
    step.robot_op = ops.front();
    step.best_alternative = solution.best_alternative(vals, cur.dfa_state, cur.u, ops.front());
    const dd::Value u2 = cur.u + gr.choice_cost[std::size_t(c)];
    const dd::Value b2 = std::min(cur.b, step.best_alternative);
    const std::uint32_t pick =
        pick_response(gr, std::uint32_t(c), policy, rng, [&](std::uint32_t t) {
          return value({t, st.step(cur.dfa_state, t), u2, b2});
        });
    step.human_op = gr.resp_op[pick];
    const std::uint32_t t = gr.resp_target[pick];
    step.after = {t, st.step(cur.dfa_state, t), u2, b2};
    ro.steps.push_back(step);
    cur = step.after;
  }
  return ro;
}

std::string format_regret_rollout(const game::Arena& arena, const game::ExplicitGame& game,
                                  const RegretRollout& r) {
  std::ostringstream os;
  os << "initial " << format_state(arena, game, r.initial.game_state) << " (dfa "
     << r.initial.dfa_state << "): regret value " << value_text(r.initial_value) << "\n";
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const RegretStep& s = r.steps[i];
    os << "step " << (i + 1) << ": " << format_state(arena, game, s.before.game_state) << " dfa "
       << s.before.dfa_state << " | utility " << s.before.u << ", best alternative "
       << value_text(s.before.b) << ", regret value " << value_text(s.value_before)
       << " | robot: " << format_op(arena, s.robot_op) << " (its best alternative "
       << value_text(s.best_alternative) << ") | human: " << format_op(arena, s.human_op) << "\n";
  }
  const RegretPlayState last = r.steps.empty() ? r.initial : r.steps.back().after;
  os << (r.reached ? "reached " : "ended at ") << format_state(arena, game, last.game_state) << ": "
     << r.end << ", utility " << last.u << ", best alternative " << value_text(last.b);
  if (r.reached) os << ", regret " << value_text(r.final_regret);
  os << "\n";
  return os.str();
}

std::string format_op(const game::Arena& arena, std::uint32_t op) {
  if (op == game::kNoMove) return "pass";
  if (op >= arena.task.operators.size()) return "op#" + std::to_string(op);
  return game::operator_name(arena.task.operators[op]);
}

std::string format_state(const game::Arena& arena, const game::ExplicitGame& game,
                         std::uint32_t game_state) {
  const auto vals = values_of(game, game_state);
  std::string out = "[";
  bool first = true;
  for (std::uint32_t a : game::true_atoms(arena.task, vals)) {
    if (!first) out += ' ';
    first = false;
    out += game::atom_name(arena.task.atoms[a]);
  }
  out += ']';
  if (game.num_vars > arena.task.variables.size()) out += " k=" + std::to_string(vals.back());
  return out;
}

std::string format_rollout(const game::Arena& arena, const game::ExplicitGame& game,
                           const Rollout& r) {
  std::ostringstream os;
  os << "initial " << format_state(arena, game, r.initial.game_state) << " (dfa "
     << r.initial.dfa_state << ", value "
     << (r.initial_value == dd::kInf ? std::string("inf") : std::to_string(r.initial_value))
     << ")\n";
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const RolloutStep& s = r.steps[i];
    os << "step " << (i + 1) << ": " << format_state(arena, game, s.before.game_state) << " dfa "
       << s.before.dfa_state << " | robot: " << format_op(arena, s.robot_op)
       << " | human: " << format_op(arena, s.human_op) << " | cost so far " << s.cost_so_far
       << "\n";
  }
  const std::int64_t total = r.steps.empty() ? 0 : r.steps.back().cost_so_far;
  os << (r.reached ? "reached " : "ended at ")
     << format_state(arena, game,
                     r.steps.empty() ? r.initial.game_state : r.steps.back().after.game_state)
     << ": " << r.end << ", total cost " << total << "\n";
  return os.str();
}

}  // namespace quasar::play
