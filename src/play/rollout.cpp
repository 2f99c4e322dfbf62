// Outcome graphs of a strategy and the humans of a rollout (see rollout.hpp).
#include "play/rollout.hpp"

#include <algorithm>
#include <unordered_map>

#include "common/error.hpp"
#include "play/stepper.hpp"

namespace quasar::play {

Outcome strategy_outcome(const synth::Strategy& strategy, std::uint64_t max_nodes,
                         const Deadline& deadline) {
  Outcome out;
  const auto& gr = strategy.game().graph;
  const Position start = strategy.initial();
  std::unordered_map<Position, std::uint32_t, synth::PositionHash> ids;
  // Id of the node at p, adding it if new; -1 (and out.truncated) at max_nodes.
  auto node = [&](const Position& p) -> std::int64_t {
    if (auto it = ids.find(p); it != ids.end()) return it->second;
    if (max_nodes && out.nodes.size() >= max_nodes) {
      out.truncated = true;
      return -1;
    }
    const auto id = std::uint32_t(out.nodes.size());
    ids.emplace(p, id);
    Outcome::Node n;
    n.position = p;
    n.accepting = strategy.accepting(p);
    n.value = strategy.value(p);
    out.nodes.push_back(std::move(n));
    return id;
  };
  node(start);
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    if ((i & 0xfff) == 0) deadline.check("strategy outcome");
    if (out.nodes[i].accepting) continue;
    const Position p = out.nodes[i].position;
    std::vector<std::uint32_t> ops = strategy.allowed(p);
    if (ops.empty()) continue;
    const std::uint32_t played = ops.front();
    std::int64_t c = -1;
    for (std::uint32_t k = gr.choice_begin[p.game_state]; k < gr.choice_begin[p.game_state + 1];
         ++k)
      if (gr.choice_op[k] == played) c = k;
    std::sort(ops.begin(), ops.end());
    out.nodes[i].allowed = ops;
    if (c < 0) continue;
    out.nodes[i].choice = c;
    out.nodes[i].note = strategy.action_note(p, played);
    for (const auto& s : strategy.successors(p, played)) {
      const std::int64_t to = node(s.to);
      if (to >= 0) out.edges.push_back({std::uint32_t(i), std::uint32_t(to), s.human_op});
    }
  }
  return out;
}

HumanPolicy parse_policy(const std::string& s) {
  if (s == "adversarial" || s == "adv" || s == "worst") return HumanPolicy::adversarial;
  if (s == "cooperative" || s == "coop" || s == "best") return HumanPolicy::cooperative;
  if (s == "pass" || s == "pass-always" || s == "none") return HumanPolicy::pass;
  if (s == "random") return HumanPolicy::random;
  if (s == "epsilon-greedy" || s == "epsilon" || s == "egreedy") return HumanPolicy::epsilon_greedy;
  throw Error(ErrorKind::usage, "unknown human policy '" + s +
                                    "' (adversarial, cooperative, pass, random, epsilon-greedy)");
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
    case HumanPolicy::epsilon_greedy:
      return "epsilon-greedy";
  }
  return "?";
}

namespace {

/// The response of highest (adversarial) or lowest value, then of highest / lowest
/// cooperative value, the first on ties. (The cooperative value only breaks ties where the
/// strategy's value does not see the difference: an admissible strategy's hopeful region,
/// where every response is a loss in the worst case; elsewhere it equals the value.)
std::size_t extreme(std::span<const HumanOption> resp, bool highest) {
  std::size_t pick = 0;
  auto key = [&](std::size_t i) { return std::pair{resp[i].value, resp[i].coop_value}; };
  for (std::size_t i = 1; i < resp.size(); ++i)
    if (highest ? key(i) > key(pick) : key(i) < key(pick)) pick = i;
  return pick;
}

class PolicyHuman final : public Human {
 public:
  PolicyHuman(HumanPolicy policy, std::uint64_t seed, double epsilon)
      : policy_(policy), rng_(seed), epsilon_(epsilon) {}
  std::size_t respond(const Position&, std::uint32_t, std::span<const HumanOption> resp) override {
    switch (policy_) {
      case HumanPolicy::random:
        return std::size_t(rng_() % resp.size());
      case HumanPolicy::pass:
        for (std::size_t i = 0; i < resp.size(); ++i)
          if (resp[i].human_op == game::kNoMove) return i;
        return 0;
      case HumanPolicy::epsilon_greedy:
        // One draw decides, a second picks: 53 random bits as a double in [0, 1).
        if (double(rng_() >> 11) * 0x1p-53 < epsilon_) return std::size_t(rng_() % resp.size());
        return extreme(resp, false);
      case HumanPolicy::adversarial:
      case HumanPolicy::cooperative:
        return extreme(resp, policy_ == HumanPolicy::adversarial);
    }
    return 0;
  }
  bool deterministic() const override {
    return policy_ != HumanPolicy::random &&
           (policy_ != HumanPolicy::epsilon_greedy || epsilon_ == 0);
  }

 private:
  HumanPolicy policy_;
  std::mt19937_64 rng_;
  double epsilon_;
};

}  // namespace

std::unique_ptr<Human> make_human(HumanPolicy policy, std::uint64_t seed, double epsilon) {
  if (!(epsilon >= 0 && epsilon <= 1))
    throw Error(ErrorKind::usage, "--epsilon must be a number in [0, 1]");
  return std::make_unique<PolicyHuman>(policy, seed, epsilon);
}

std::string format_op(const game::Arena& arena, std::uint32_t op) {
  if (op == game::kNoMove) return "pass";
  if (op >= arena.task.operators.size()) return "op#" + std::to_string(op);
  return game::operator_name(arena.task.operators[op]);
}

std::string format_state(const game::Arena& arena, const game::ExplicitGame& game,
                         std::uint32_t game_state) {
  const auto vals = game.values(game_state);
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

}  // namespace quasar::play
