// Plays of a strategy: the solution model, the interactive loop and autoplay (see play.hpp).
#include "play/play.hpp"

#include <algorithm>
#include <charconv>
#include <random>

#include "common/error.hpp"

namespace quasar::play {
namespace {

std::span<const std::uint32_t> values_of(const game::ExplicitGame& g, std::uint32_t s) {
  return {g.state_values.data() + std::size_t(s) * g.num_vars, g.num_vars};
}

/// What both models share: the game graph, the DFA steps, the choice lookup.
class GraphModel : public StrategyModel {
 public:
  GraphModel(const game::ExplicitGame& g, const game::DfaView& d)
      : game_(g), dfa_(d), label_(d.props.size() + 1) {
    if (!d.step) throw Error(ErrorKind::usage, "play: incomplete DFA view");
    if (g.graph.num_states() == 0) throw Error(ErrorKind::usage, "play: empty game");
  }
  const game::ExplicitGame& game() const override { return game_; }
  Position initial() const override { return {game_.graph.initial, dfa_.initial, 0, dd::kInf}; }
  bool accepting(const Position& p) const override { return dfa_.accepting.at(p.dfa_state) != 0; }

  std::vector<RobotOption> robot_options(const Position& p) const override {
    std::vector<RobotOption> out;
    if (accepting(p)) return out;
    const auto& gr = game_.graph;
    const auto opt = optimal(p);
    for (std::uint32_t c = gr.choice_begin[p.game_state]; c < gr.choice_begin[p.game_state + 1];
         ++c) {
      RobotOption o;
      o.op = gr.choice_op[c];
      o.cost = gr.choice_cost[c];
      o.optimal = std::find(opt.begin(), opt.end(), o.op) != opt.end();
      o.value = choice_value(p, c, successors(p, c));
      out.push_back(o);
    }
    return out;
  }
  std::vector<HumanOption> responses(const Position& p, std::uint32_t op) const override {
    const std::int64_t c = find_choice(p.game_state, op);
    if (c < 0) return {};
    return successors(p, std::uint32_t(c));
  }

 protected:
  /// The strategy's optimal operators at p (ascending).
  virtual std::vector<std::uint32_t> optimal(const Position& p) const = 0;
  /// The position after choice c and a response leading to game state t.
  virtual Position next(const Position& p, std::uint32_t c, std::uint32_t t) const = 0;
  /// σ(p, c) from the responses' values.
  virtual dd::Value choice_value(const Position& p, std::uint32_t c,
                                 std::span<const HumanOption> resp) const = 0;

  std::span<const std::uint32_t> vals(std::uint32_t s) const { return values_of(game_, s); }
  std::int64_t cost(std::uint32_t c) const { return game_.graph.choice_cost[c]; }
  std::uint32_t op_of(std::uint32_t c) const { return game_.graph.choice_op[c]; }
  std::uint32_t step_dfa(std::uint32_t z, std::uint32_t s) const {
    const auto v = values_of(game_, s);
    for (std::size_t i = 0; i < dfa_.props.size(); ++i)
      label_[i] = v[dfa_.props[i].var] == dfa_.props[i].value ? 1 : 0;
    // vector<char> as bool storage: std::span<const bool> needs contiguous bools.
    return dfa_.step(
        z, std::span<const bool>(reinterpret_cast<const bool*>(label_.data()), dfa_.props.size()));
  }

 private:
  std::vector<HumanOption> successors(const Position& p, std::uint32_t c) const {
    std::vector<HumanOption> out;
    const auto& gr = game_.graph;
    for (std::uint32_t r = gr.resp_begin[c]; r < gr.resp_begin[c + 1]; ++r) {
      HumanOption h;
      h.op = gr.resp_op[r];
      h.to = next(p, c, gr.resp_target[r]);
      h.value = value(h.to);
      out.push_back(h);
    }
    return out;
  }
  std::int64_t find_choice(std::uint32_t s, std::uint32_t op) const {
    const auto& gr = game_.graph;
    for (std::uint32_t c = gr.choice_begin[s]; c < gr.choice_begin[s + 1]; ++c)
      if (gr.choice_op[c] == op) return c;
    return -1;
  }

  const game::ExplicitGame& game_;
  const game::DfaView& dfa_;
  mutable std::vector<char> label_;
};

dd::Value worst_of(std::span<const HumanOption> resp) {
  dd::Value w = 0;
  for (const auto& h : resp) w = std::max(w, h.value);
  return resp.empty() ? dd::kInf : w;
}

class SolutionModel final : public GraphModel {
 public:
  SolutionModel(const game::ExplicitGame& g, const game::DfaView& d, const synth::Solution& s)
      : GraphModel(g, d), sol_(s) {}
  synth::Objective objective() const override { return sol_.objective(); }
  dd::Value value(const Position& p) const override {
    return sol_.value(vals(p.game_state), p.dfa_state);
  }

 protected:
  std::vector<std::uint32_t> optimal(const Position& p) const override {
    return sol_.optimal_ops(vals(p.game_state), p.dfa_state);
  }
  Position next(const Position& p, std::uint32_t c, std::uint32_t t) const override {
    return {t, step_dfa(p.dfa_state, t), p.u + cost(c), p.b};
  }
  /// Min-max: cost + worst successor; cooperative: cost + best; qualitative: the worst
  /// response (0 or kInf, no costs).
  dd::Value choice_value(const Position&, std::uint32_t c,
                         std::span<const HumanOption> resp) const override {
    if (resp.empty()) return dd::kInf;
    dd::Value best = dd::kInf;
    for (const auto& h : resp) best = std::min(best, h.value);
    const dd::Value worst = worst_of(resp);
    if (sol_.objective() == synth::Objective::qual) return worst;
    const dd::Value v = sol_.objective() == synth::Objective::coop ? best : worst;
    return v == dd::kInf ? dd::kInf : v + cost(c);
  }

 private:
  const synth::Solution& sol_;
};

class RegretModel final : public GraphModel {
 public:
  RegretModel(const game::ExplicitGame& g, const game::DfaView& d, const synth::RegretSolution& s)
      : GraphModel(g, d), sol_(s) {}
  synth::Objective objective() const override { return synth::Objective::regret; }
  bool regret() const override { return true; }
  dd::Value value(const Position& p) const override {
    if (p.u > budget()) return dd::kInf;  // beyond B: the trap
    return sol_.value(vals(p.game_state), p.dfa_state, p.u, p.b);
  }

 protected:
  std::vector<std::uint32_t> optimal(const Position& p) const override {
    return sol_.optimal_ops(vals(p.game_state), p.dfa_state, p.u, p.b);
  }
  Position next(const Position& p, std::uint32_t c, std::uint32_t t) const override {
    // ba belongs to the robot's action: every response shares the new b (§9.10).
    const dd::Value ba = sol_.best_alternative(vals(p.game_state), p.dfa_state, p.u, op_of(c));
    return {t, step_dfa(p.dfa_state, t), p.u + cost(c), std::min(p.b, ba)};
  }
  dd::Value choice_value(const Position&, std::uint32_t,
                         std::span<const HumanOption> resp) const override {
    return worst_of(resp);
  }

 private:
  dd::Value budget() const { return sol_.report().budget; }
  const synth::RegretSolution& sol_;
};

/// The deterministic robot choice: the optimal option with the lowest operator index.
std::optional<std::size_t> default_choice(std::span<const RobotOption> options) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < options.size(); ++i)
    if (options[i].optimal && options[i].value != dd::kInf &&
        (!best || options[i].op < options[*best].op))
      best = i;
  return best;
}

Step make_step(const StrategyModel& model, const Play& play, std::span<const RobotOption> options,
               std::size_t robot, const HumanOption& response) {
  Step s;
  s.before = play.current();
  s.value_before = model.value(s.before);
  for (const auto& o : options)
    if (o.optimal) s.optimal.push_back(o.op);
  std::sort(s.optimal.begin(), s.optimal.end());
  s.robot_op = options[robot].op;
  s.robot_value = options[robot].value;
  s.cost = options[robot].cost;
  s.human_op = response.op;
  s.after = response.to;
  s.value_after = response.value;
  s.cost_so_far = play.total_cost() + s.cost;
  return s;
}

Play start(const StrategyModel& model) {
  Play p;
  p.objective = model.objective();
  p.regret = model.regret();
  p.initial = model.initial();
  p.initial_value = model.value(p.initial);
  return p;
}

/// Checks before a robot turn; true (and p.end set) when the play is over.
bool over(const StrategyModel& model, Play& p, std::span<const RobotOption> options,
          std::uint32_t max_steps) {
  if (model.accepting(p.current())) {
    p.finished = true;
    p.end = "task completed";
    return true;
  }
  if (p.steps.size() >= max_steps) {
    p.end = "stopped after " + std::to_string(max_steps) + " steps";
    return true;
  }
  if (!default_choice(options)) {
    p.end = options.empty() ? "the robot has no action here"
                            : "no winning action here: the human can prevent the task";
    return true;
  }
  return false;
}

/// Reads one command. What is the same at both turns is handled here: end of input and
/// `q` end the play (nullopt, p.end set); help and bad input are answered (kind help /
/// invalid: the caller asks again).
std::optional<PlayCommand> ask(PlayIo& io, Play& p, std::size_t n, std::optional<std::size_t> def,
                               const char* turn) {
  const auto line = io.read_line();
  if (!line) {
    p.end = "quit (end of input)";
    return std::nullopt;
  }
  const PlayCommand c = parse_command(*line, n, def);
  if (c.kind == PlayCommand::quit) {
    p.end = "quit";
    return std::nullopt;
  }
  if (c.kind == PlayCommand::help) io.notice(PlayIo::Notice::help, turn);
  if (c.kind == PlayCommand::invalid) io.notice(PlayIo::Notice::bad_input, *line);
  return c;
}

}  // namespace

std::unique_ptr<StrategyModel> solution_model(const game::ExplicitGame& game,
                                              const game::DfaView& dfa,
                                              const synth::Solution& solution) {
  return std::make_unique<SolutionModel>(game, dfa, solution);
}

std::unique_ptr<StrategyModel> regret_model(const game::ExplicitGame& game,
                                            const game::DfaView& dfa,
                                            const synth::RegretSolution& solution) {
  return std::make_unique<RegretModel>(game, dfa, solution);
}

std::optional<dd::Value> Play::play_regret() const {
  if (!regret || !finished) return std::nullopt;
  const Position& p = current();
  return p.u - std::min<dd::Value>(p.u, p.b);
}

std::vector<ResponseEffect> response_effects(std::span<const HumanOption> responses) {
  std::vector<ResponseEffect> out(responses.size());
  if (responses.empty()) return out;
  dd::Value base = responses.front().value;
  for (const auto& r : responses) base = std::min(base, r.value);
  for (const auto& r : responses)
    if (r.op == game::kNoMove) base = r.value;
  for (std::size_t i = 0; i < responses.size(); ++i) {
    const dd::Value v = responses[i].value;
    out[i].matters = v > base;
    out[i].by = !out[i].matters ? 0 : v == dd::kInf ? dd::kInf : v - base;
  }
  return out;
}

std::string value_text(dd::Value v) {
  return v == dd::kInf ? "inf" : std::to_string(v);
}

PlayCommand parse_command(std::string_view line, std::size_t n,
                          std::optional<std::size_t> default_index) {
  while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
    line.remove_suffix(1);
  PlayCommand c;
  if (line.empty()) {
    if (default_index) c = {PlayCommand::pick, *default_index};
    return c;
  }
  if (line == "u" || line == "undo") return {PlayCommand::undo, 0};
  if (line == "q" || line == "quit") return {PlayCommand::quit, 0};
  if (line == "?" || line == "h" || line == "help") return {PlayCommand::help, 0};
  if (line == "a" || line == "all") return {PlayCommand::show_all, 0};
  if (line == "p" || line == "pass") return n > 0 ? PlayCommand{PlayCommand::pick, 0} : c;
  std::size_t k = 0;
  const auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), k);
  // 1-based: valid numbers are exactly 1..n (the reference's check let n+1 through, §7).
  if (ec == std::errc() && ptr == line.data() + line.size() && k >= 1 && k <= n)
    return {PlayCommand::pick, k - 1};
  return c;
}

Play play_interactive(const StrategyModel& model, PlayIo& io, const PlayOptions& opt) {
  Play p = start(model);
  // The robot option chosen for the step being played: set once the robot has moved and
  // the human is to answer.
  std::optional<std::size_t> robot;
  bool all = false;     // show every robot action before the next question
  bool reshow = false;  // show the robot's turn again (after an undo)
  // Takes back the last committed step; the robot's move of that step stays chosen, so the
  // play is back at that step's human turn.
  auto undo_step = [&] {
    if (p.steps.empty()) {
      io.notice(PlayIo::Notice::nothing_to_undo, "");
      return;
    }
    const std::uint32_t op = p.steps.back().robot_op;
    p.steps.pop_back();
    const auto prev = model.robot_options(p.current());
    for (std::size_t i = 0; i < prev.size(); ++i)
      if (prev[i].op == op) robot = i;
    io.notice(PlayIo::Notice::undone, std::to_string(p.steps.size()));
    reshow = true;
  };
  while (true) {
    const std::vector<RobotOption> options = model.robot_options(p.current());
    if (!robot) {
      if (over(model, p, options, opt.max_steps)) return p;
      const std::size_t def = *default_choice(options);
      io.robot_turn(p, options, opt.choose_robot, def, all || opt.choose_robot);
      all = reshow = false;
      if (!opt.choose_robot) {
        robot = def;
        continue;
      }
      const auto c = ask(io, p, options.size(), def, "robot");
      if (!c) return p;
      if (c->kind == PlayCommand::pick) {
        if (options[c->index].value == dd::kInf)
          // Listed for information; the strategy cannot go on from a losing action.
          io.notice(PlayIo::Notice::bad_input,
                    std::to_string(c->index + 1) + " (that action loses: value inf)");
        else
          robot = c->index;
      } else if (c->kind == PlayCommand::undo) {
        undo_step();
      }  // show_all: the list shown is already complete
      continue;
    }
    // The human's turn after options[*robot].
    const RobotOption& ro = options.at(*robot);
    const std::vector<HumanOption> resp = model.responses(p.current(), ro.op);
    if (resp.empty()) throw Error(ErrorKind::internal, "play: robot action without responses");
    if (all || reshow) {
      io.robot_turn(p, options, false, *robot, all);
      all = reshow = false;
    }
    io.human_turn(p, ro.op, resp);
    const auto c = ask(io, p, resp.size(), std::nullopt, "human");
    if (!c) return p;
    if (c->kind == PlayCommand::pick) {
      p.steps.push_back(make_step(model, p, options, *robot, resp[c->index]));
      robot.reset();
    } else if (c->kind == PlayCommand::undo) {
      if (opt.choose_robot) {
        robot.reset();  // back to this step's robot choice
        io.notice(PlayIo::Notice::undone, std::to_string(p.steps.size()));
      } else {
        undo_step();
      }
    } else if (c->kind == PlayCommand::show_all) {
      all = true;
    }
  }
}

Play autoplay(const StrategyModel& model, HumanPolicy policy, std::uint64_t seed,
              std::uint32_t max_steps) {
  Play p = start(model);
  std::mt19937_64 rng(seed);
  while (true) {
    const std::vector<RobotOption> options = model.robot_options(p.current());
    if (over(model, p, options, max_steps)) return p;
    const std::size_t robot = *default_choice(options);
    const std::vector<HumanOption> resp = model.responses(p.current(), options[robot].op);
    if (resp.empty()) throw Error(ErrorKind::internal, "play: robot action without responses");
    std::size_t pick = 0;
    switch (policy) {
      case HumanPolicy::random:
        pick = std::size_t(rng() % resp.size());
        break;
      case HumanPolicy::pass:
        for (std::size_t i = 0; i < resp.size(); ++i)
          if (resp[i].op == game::kNoMove) {
            pick = i;
            break;
          }
        break;
      case HumanPolicy::adversarial:
      case HumanPolicy::cooperative:
        for (std::size_t i = 1; i < resp.size(); ++i) {
          const bool better = policy == HumanPolicy::adversarial ? resp[i].value > resp[pick].value
                                                                 : resp[i].value < resp[pick].value;
          if (better) pick = i;
        }
        break;
    }
    p.steps.push_back(make_step(model, p, options, robot, resp[pick]));
  }
}

}  // namespace quasar::play
