// Test helper: builds a game::GameGraph from a per-state list of robot choices, each
// with its operator, cost and the targets of its human responses (all "pass" responses).
#pragma once

#include <cstdint>
#include <vector>

#include "game/explicit_game.hpp"

namespace quasar::synth::testing {

struct ChoiceSpec {
  std::uint32_t op;
  std::int64_t cost;
  std::vector<std::uint32_t> targets;
};

inline void build_graph(const std::vector<std::vector<ChoiceSpec>>& states, game::GameGraph& g) {
  g.choice_begin.push_back(0);
  g.resp_begin.push_back(0);
  for (const auto& cs : states) {
    for (const auto& c : cs) {
      g.choice_op.push_back(c.op);
      g.choice_cost.push_back(c.cost);
      for (auto t : c.targets) {
        g.resp_target.push_back(t);
        g.resp_op.push_back(game::kNoMove);
      }
      g.resp_begin.push_back(std::uint32_t(g.resp_target.size()));
    }
    g.choice_begin.push_back(std::uint32_t(g.choice_op.size()));
  }
}

}  // namespace quasar::synth::testing
