// Counter-strategies of the human in a lost game (see counter.hpp).
#include "play/counter.hpp"

#include <sstream>
#include <unordered_map>

#include "common/checked.hpp"
#include "common/error.hpp"
#include "play/stepper.hpp"

namespace quasar::play {

using detail::Stepper;

CounterStrategy counter_strategy(const game::ExplicitGame& game, const game::DfaView& dfa,
                                 const synth::Solution& solution, std::uint64_t max_nodes,
                                 const Deadline& deadline) {
  CounterStrategy out;
  const auto& gr = game.graph;
  if (gr.num_states() == 0) return out;
  Stepper st(game, dfa);
  auto losing = [&](std::uint32_t s, std::uint32_t z) {
    return !st.accepting(z) && solution.value(game.values(s), z) == dd::kInf;
  };
  if (!losing(gr.initial, dfa.initial))
    throw Error(ErrorKind::usage, "counter-strategy: the robot wins from the initial state");
  std::unordered_map<std::uint64_t, std::uint32_t> ids;
  auto node = [&](std::uint32_t s, std::uint32_t z) -> std::int64_t {
    const std::uint64_t k = (std::uint64_t(s) << 32) | z;
    if (auto it = ids.find(k); it != ids.end()) return it->second;
    if (max_nodes && out.nodes.size() >= max_nodes) {
      out.truncated = true;
      return -1;
    }
    const auto id = std::uint32_t(out.nodes.size());
    ids.emplace(k, id);
    out.nodes.push_back({{s, z}, {}});
    return id;
  };
  node(gr.initial, dfa.initial);
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    if ((i & 0xfff) == 0) deadline.check("counter-strategy");
    const PlayState ps = out.nodes[i].state;
    for (std::uint32_t c = gr.choice_begin[ps.game_state]; c < gr.choice_begin[ps.game_state + 1];
         ++c) {
      if (gr.resp_begin[c] == gr.resp_begin[c + 1]) continue;  // cannot be played
      std::int64_t pick = -1;
      std::uint32_t pick_z = 0;
      for (std::uint32_t r = gr.resp_begin[c]; r < gr.resp_begin[c + 1]; ++r) {
        const std::uint32_t t = gr.resp_target[r];
        const std::uint32_t z = st.step(ps.dfa_state, t);
        if (losing(t, z)) {
          pick = r;  // the pass comes first, so it wins ties
          pick_z = z;
          break;
        }
      }
      if (pick < 0)
        throw Error(ErrorKind::internal,
                    "counter-strategy: a robot choice at a losing state has no counter");
      const std::int64_t to = node(gr.resp_target[std::size_t(pick)], pick_z);
      if (to < 0) continue;
      out.nodes[i].counters.push_back(
          {gr.choice_op[c], gr.resp_op[std::size_t(pick)], std::uint32_t(to)});
    }
  }
  return out;
}

CounterPlay counter_play(const CounterStrategy& strategy, std::uint32_t max_steps) {
  CounterPlay play;
  if (strategy.nodes.empty()) {
    play.end = "stuck";
    return play;
  }
  play.initial = strategy.nodes[0].state;
  std::unordered_map<std::uint32_t, std::uint32_t> seen{{0, 0}};  // node -> step index
  std::uint32_t cur = 0;
  while (true) {
    const auto& n = strategy.nodes[cur];
    if (n.counters.empty()) {
      play.end = "stuck";
      return play;
    }
    if (play.steps.size() >= max_steps) {
      play.end = "max_steps";
      return play;
    }
    const CounterStrategy::Counter* c = &n.counters.front();
    for (const auto& k : n.counters)
      if (!seen.count(k.to)) {
        c = &k;
        break;
      }
    CounterStep step;
    step.before = n.state;
    step.robot_op = c->robot_op;
    step.human_op = c->human_op;
    step.after = strategy.nodes[c->to].state;
    step.robot_choices = std::uint32_t(n.counters.size());
    play.steps.push_back(step);
    if (auto it = seen.find(c->to); it != seen.end()) {
      play.end = "cycle";
      play.cycle_to = it->second;
      return play;
    }
    seen.emplace(c->to, std::uint32_t(play.steps.size()));
    cur = c->to;
  }
}

std::string format_counter_play(const game::Arena& arena, const game::ExplicitGame& game,
                                const CounterPlay& play) {
  std::ostringstream os;
  for (std::size_t i = 0; i < play.steps.size(); ++i) {
    const auto& s = play.steps[i];
    os << "  " << i << ": " << format_state(arena, game, s.before.game_state)
       << " | robot: " << format_op(arena, s.robot_op) << " | human counters: "
       << (s.human_op == game::kNoMove ? std::string("passes (enough)")
                                       : format_op(arena, s.human_op));
    if (s.robot_choices > 1)
      os << " (each of the " << s.robot_choices << " robot actions is countered)";
    os << "\n";
  }
  if (play.end == "cycle")
    os << "  -> back to the state of step " << play.cycle_to
       << ": the human can repeat this forever, the task is never completed\n";
  else if (play.end == "stuck")
    os << "  -> "
       << (play.steps.empty() ? std::string("the robot has no action at all")
                              : "the robot has no action left in " +
                                    format_state(arena, game, play.steps.back().after.game_state))
       << "\n";
  else
    os << "  -> (shown up to " << play.steps.size() << " steps; the counters go on)\n";
  return os.str();
}

}  // namespace quasar::play

namespace quasar::play {

WorstCase explain_worst_case(const game::ExplicitGame& game, const game::DfaView& dfa,
                             const synth::Solution& solution, std::uint32_t max_steps) {
  WorstCase w;
  const auto strategy = synth::solution_strategy(game, dfa, solution);
  w.play = autoplay(*strategy, HumanPolicy::adversarial, 0, max_steps);
  for (std::size_t i = 0; i < w.play.steps.size(); ++i) {
    const Step& s = w.play.steps[i];
    if (s.human_op == game::kNoMove) continue;
    Intervention iv;
    iv.step = std::uint32_t(i);
    iv.human_op = s.human_op;
    iv.value_after = s.value_after;
    for (const HumanOption& h : strategy->successors(s.before, s.robot_op))
      if (h.human_op == game::kNoMove) iv.value_if_pass = h.value;
    if (iv.value_if_pass == dd::kInf || iv.value_after > iv.value_if_pass)
      w.interventions.push_back(iv);
  }
  return w;
}

std::string format_interventions(const game::Arena& arena, const WorstCase& w) {
  std::ostringstream os;
  const auto v = [](dd::Value x) { return value_text(x); };
  for (const auto& iv : w.interventions) {
    os << "  step " << iv.step + 1 << ": the human plays " << format_op(arena, iv.human_op)
       << ": remaining cost " << v(iv.value_after);
    if (iv.value_if_pass != dd::kInf)
      os << " instead of " << iv.value_if_pass << " (+" << iv.value_after - iv.value_if_pass << ")";
    else
      os << " (the human could not pass here)";
    os << "\n";
  }
  if (w.interventions.empty()) os << "  none: the worst case is the human passing\n";
  return os.str();
}

}  // namespace quasar::play
