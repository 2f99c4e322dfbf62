// The strategy contract's three adapters (strategy.hpp): Solution (empty memory),
// RegretSolution (u, b) and the permissive admissible strategy (its own positions).
#include "synth/strategy.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "synth/admissible_values.hpp"

namespace quasar::synth {

std::size_t PositionHash::operator()(const Position& p) const {
  std::uint64_t h = (std::uint64_t(p.game_state) << 32 | p.dfa_state) * 0x9e3779b97f4a7c15ULL;
  for (std::int64_t w : p.memory.word)
    h = (h ^ std::uint64_t(w)) * 0xbf58476d1ce4e5b9ULL + (h >> 29);
  return std::size_t(h);
}

namespace {

/// What every adapter shares: the reachable game graph, the DFA steps and the choice
/// lookup. A subclass says what the memory becomes after a choice and a response.
class GraphStrategy : public Strategy {
 public:
  GraphStrategy(const game::ExplicitGame& g, const game::DfaView& d)
      : game_(g), dfa_(d), stepper_(d, "play") {
    if (g.graph.num_states() == 0) throw Error(ErrorKind::usage, "play: empty game");
  }
  const game::ExplicitGame& game() const override { return game_; }
  bool accepting(const Position& p) const override { return dfa_.accepting.at(p.dfa_state) != 0; }

  std::vector<Action> actions(const Position& p) const override {
    std::vector<Action> out;
    if (accepting(p)) return out;
    const auto& gr = game_.graph;
    for (std::uint32_t c = gr.choice_begin[p.game_state]; c < gr.choice_begin[p.game_state + 1];
         ++c)
      out.push_back({gr.choice_op[c], gr.choice_cost[c]});
    return out;
  }

  std::vector<Successor> successors(const Position& p, std::uint32_t op) const override {
    std::vector<Successor> out;
    const std::int64_t c = find_choice(p.game_state, op);
    if (c < 0) return out;
    const auto& gr = game_.graph;
    for (std::uint32_t r = gr.resp_begin[c]; r < gr.resp_begin[c + 1]; ++r) {
      Successor s;
      s.human_op = gr.resp_op[r];
      const std::uint32_t t = gr.resp_target[r];
      s.to = {t, step_dfa(p.dfa_state, t), next_memory(p, std::uint32_t(c), r)};
      s.value = value(s.to);
      s.coop_value = cooperative_value(s.to);
      out.push_back(s);
    }
    return out;
  }

 protected:
  /// The memory after choice c (of p's game state) and its response r.
  virtual Memory next_memory(const Position& p, std::uint32_t c, std::uint32_t r) const = 0;

  std::span<const std::uint32_t> vals(std::uint32_t s) const { return game_.values(s); }
  std::int64_t find_choice(std::uint32_t s, std::uint32_t op) const {
    const auto& gr = game_.graph;
    for (std::uint32_t c = gr.choice_begin[s]; c < gr.choice_begin[s + 1]; ++c)
      if (gr.choice_op[c] == op) return c;
    return -1;
  }
  std::uint32_t step_dfa(std::uint32_t z, std::uint32_t s) const {
    return stepper_.step(z, vals(s));
  }

  const game::ExplicitGame& game_;
  const game::DfaView& dfa_;

 private:
  game::DfaStepper stepper_;
};

dd::Value worst_of(std::span<const Successor> succ) {
  dd::Value w = 0;
  for (const auto& s : succ) w = std::max(w, s.value);
  return succ.empty() ? dd::kInf : w;
}

dd::Value best_of(std::span<const Successor> succ) {
  dd::Value b = dd::kInf;
  for (const auto& s : succ) b = std::min(b, s.value);
  return b;
}

class SolutionStrategy final : public GraphStrategy {
 public:
  SolutionStrategy(const game::ExplicitGame& g, const game::DfaView& d, const Solution& s)
      : GraphStrategy(g, d), sol_(s) {}
  Objective objective() const override { return sol_.objective(); }
  Position initial() const override { return {game_.graph.initial, dfa_.initial, {}}; }
  dd::Value value(const Position& p) const override {
    return sol_.value(vals(p.game_state), p.dfa_state);
  }
  std::vector<std::uint32_t> allowed(const Position& p) const override {
    if (accepting(p)) return {};
    return sol_.optimal_ops(vals(p.game_state), p.dfa_state);
  }
  /// Min-max: cost + worst successor; cooperative: cost + best; qualitative: the worst
  /// response (0 or kInf, no costs).
  dd::Value action_value(std::int64_t cost, std::span<const Successor> succ) const override {
    if (succ.empty()) return dd::kInf;
    if (sol_.objective() == Objective::qual) return worst_of(succ);
    const dd::Value v = sol_.objective() == Objective::coop ? best_of(succ) : worst_of(succ);
    return v == dd::kInf ? dd::kInf : v + cost;
  }
  std::string stuck_reason() const override {
    return "no winning action here: the human can prevent the task";
  }

 protected:
  Memory next_memory(const Position&, std::uint32_t, std::uint32_t) const override { return {}; }

 private:
  const Solution& sol_;
};

/// Regret memory: word 0 = u (the robot's cost so far), word 1 = b (the best alternative
/// seen so far, kInf = none yet).
class RegretStrategy final : public GraphStrategy {
 public:
  RegretStrategy(const game::ExplicitGame& g, const game::DfaView& d, const RegretSolution& s)
      : GraphStrategy(g, d), sol_(s) {}
  Objective objective() const override { return Objective::regret; }
  std::vector<std::string> memory_names() const override { return {"u", "b"}; }
  Position initial() const override {
    Position p{game_.graph.initial, dfa_.initial, {}};
    p.memory.word[1] = dd::kInf;
    return p;
  }
  dd::Value value(const Position& p) const override {
    if (u(p) > sol_.report().budget) return dd::kInf;  // beyond B: the trap
    return sol_.value(vals(p.game_state), p.dfa_state, u(p), b(p));
  }
  std::vector<std::uint32_t> allowed(const Position& p) const override {
    if (accepting(p) || u(p) > sol_.report().budget) return {};
    return sol_.optimal_ops(vals(p.game_state), p.dfa_state, u(p), b(p));
  }
  dd::Value action_value(std::int64_t, std::span<const Successor> succ) const override {
    return worst_of(succ);
  }
  std::optional<dd::Value> action_note(const Position& p, std::uint32_t op) const override {
    return sol_.best_alternative(vals(p.game_state), p.dfa_state, u(p), op);
  }
  const char* action_note_name() const override { return "best_alternative"; }
  std::optional<dd::Value> budget() const override { return sol_.report().budget; }
  std::string stuck_reason() const override {
    return "no action finishes the task within the budget from here";
  }

 protected:
  Memory next_memory(const Position& p, std::uint32_t c, std::uint32_t) const override {
    // ba belongs to the robot's action: every response shares the new b (§9.10).
    const auto& gr = game_.graph;
    const dd::Value alternative =
        sol_.best_alternative(vals(p.game_state), p.dfa_state, u(p), gr.choice_op[c]);
    Memory m;
    m.word[0] = u(p) + gr.choice_cost[c];
    m.word[1] = std::min(b(p), alternative);
    return m;
  }

 private:
  static dd::Value u(const Position& p) { return p.memory.word[0]; }
  static dd::Value b(const Position& p) { return p.memory.word[1]; }
  const RegretSolution& sol_;
};

/// Admissible memory: word 0 = cost so far, 1 = the least open promise (kInf = none),
/// 2 = lock (1 = committed to a worst-case optimal play), 3 = the index of the permissive
/// strategy's position (-1 = outside the strategy: past the budget or after an action it
/// does not allow).
class AdmissibleStrategy final : public GraphStrategy {
 public:
  AdmissibleStrategy(const game::ExplicitGame& g, const game::DfaView& d,
                     const game::ProductGame& product, const game::TurnGame& turn,
                     const AdmissibleResult& r)
      : GraphStrategy(g, d), turn_(turn), result_(r) {
    // Product state p is turn-game state p, its choices the game state's in order.
    if (turn.num_states() < product.graph.num_states() || product.graph.initial != turn.initial)
      throw Error(ErrorKind::internal, "admissible_strategy: the turn game is not the product's");
    minmax_ = admissible_detail::minmax_values(turn, nullptr);
    coop_ = admissible_detail::coop_values(turn, nullptr);
  }
  Objective objective() const override {
    switch (result_.objective) {
      case AdmissibleObjective::admissible:
        return Objective::admissible;
      case AdmissibleObjective::admissible_winning:
        return Objective::admissible_winning;
      case AdmissibleObjective::best_effort:
        return Objective::best_effort;
    }
    return Objective::admissible;
  }
  std::vector<std::string> memory_names() const override { return {"cost", "promise", "lock"}; }
  bool permissive() const override { return true; }
  Position initial() const override {
    return {game_.graph.initial, dfa_.initial,
            memory_of(result_.strategy.positions.empty() ? -1 : 0)};
  }
  /// The adversarial value still to pay, when the play can be forced within the budget.
  dd::Value value(const Position& p) const override {
    const std::int64_t i = index(p);
    if (i < 0) return dd::kInf;
    const std::int64_t a = minmax_[result_.strategy.positions[std::size_t(i)].state];
    if (a == admissible_detail::kNoValue || a > result_.budget - p.memory.word[0]) return dd::kInf;
    return a;
  }
  dd::Value cooperative_value(const Position& p) const override {
    const std::int64_t i = index(p);
    if (i < 0) return dd::kInf;
    const std::int64_t c = coop_[result_.strategy.positions[std::size_t(i)].state];
    if (c == admissible_detail::kNoValue || c > result_.budget - p.memory.word[0]) return dd::kInf;
    return c;
  }
  std::vector<std::uint32_t> allowed(const Position& p) const override {
    const std::int64_t i = index(p);
    if (i < 0 || accepting(p)) return {};
    const std::uint32_t v = result_.strategy.positions[std::size_t(i)].state;
    const auto& gr = game_.graph;
    std::vector<std::pair<dd::Value, std::uint32_t>> ranked;  // (cooperative total, op)
    for (const AllowedMove& m : result_.strategy.moves[std::size_t(i)]) {
      const std::uint32_t c = gr.choice_begin[p.game_state] + (m.edge - turn_.edge_begin[v]);
      const std::int64_t coop_value = coop_[turn_.edge_dst[m.edge]];
      const dd::Value total = coop_value == admissible_detail::kNoValue
                                  ? dd::kInf
                                  : coop_value + turn_.edge_weight[m.edge];
      ranked.emplace_back(total, gr.choice_op[c]);
    }
    std::sort(ranked.begin(), ranked.end());
    std::vector<std::uint32_t> ops;
    for (const auto& [total, op] : ranked) ops.push_back(op);
    return ops;
  }
  dd::Value action_value(std::int64_t cost, std::span<const Successor> succ) const override {
    const dd::Value w = worst_of(succ);
    return w == dd::kInf ? dd::kInf : w + cost;
  }
  std::string stuck_reason() const override {
    return "the strategy allows no action here (past the budget, or no admissible "
           "strategy exists)";
  }
  std::string tie_break() const override {
    return "least cooperative cost, then lowest operator index";
  }
  std::optional<dd::Value> budget() const override {
    if (result_.ranking == AdmissibleRanking::refined) return std::nullopt;  // budget-free
    return result_.budget;
  }

 protected:
  Memory next_memory(const Position& p, std::uint32_t c, std::uint32_t r) const override {
    const std::int64_t i = index(p);
    if (i < 0) return memory_of(-1);
    const auto& gr = game_.graph;
    const std::uint32_t v = result_.strategy.positions[std::size_t(i)].state;
    const std::uint32_t e = turn_.edge_begin[v] + (c - gr.choice_begin[p.game_state]);
    const std::int64_t next = first_successor(std::uint32_t(i), e);
    if (next < 0 || gr.resp_begin[c + 1] - gr.resp_begin[c] == 1) return memory_of(next);
    // Several responses: the move went to the human state of the turn game, whose edges
    // are the responses in order.
    const std::uint32_t h = result_.strategy.positions[std::size_t(next)].state;
    return memory_of(
        first_successor(std::uint32_t(next), turn_.edge_begin[h] + (r - gr.resp_begin[c])));
  }

 private:
  static std::int64_t index(const Position& p) { return p.memory.word[3]; }
  std::int64_t first_successor(std::uint32_t position, std::uint32_t edge) const {
    for (const AllowedMove& m : result_.strategy.moves[position])
      if (m.edge == edge) return m.successors.empty() ? -1 : std::int64_t(m.successors.front());
    return -1;
  }
  Memory memory_of(std::int64_t i) const {
    Memory m;
    m.word[3] = i;
    if (i < 0) {
      m.word[1] = dd::kInf;
      return m;
    }
    const AdmissiblePosition& q = result_.strategy.positions[std::size_t(i)];
    m.word[0] = q.cost;
    m.word[1] = q.lock || q.promise > result_.budget ? dd::kInf : q.promise;  // locked: none
    m.word[2] = q.lock ? 1 : 0;
    return m;
  }

  const game::TurnGame& turn_;
  const AdmissibleResult& result_;
  std::vector<std::int64_t> minmax_, coop_;
};

}  // namespace

std::unique_ptr<Strategy> solution_strategy(const game::ExplicitGame& game,
                                            const game::DfaView& dfa, const Solution& solution) {
  return std::make_unique<SolutionStrategy>(game, dfa, solution);
}

std::unique_ptr<Strategy> regret_strategy(const game::ExplicitGame& game, const game::DfaView& dfa,
                                          const RegretSolution& solution) {
  return std::make_unique<RegretStrategy>(game, dfa, solution);
}

std::unique_ptr<Strategy> admissible_strategy(const game::ExplicitGame& game,
                                              const game::DfaView& dfa,
                                              const game::ProductGame& product,
                                              const game::TurnGame& turn_game,
                                              const AdmissibleResult& result) {
  return std::make_unique<AdmissibleStrategy>(game, dfa, product, turn_game, result);
}

}  // namespace quasar::synth
