// Plays of a strategy: the turns, the interactive loop, autoplay, simulations (play.hpp).
#include "play/play.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "common/checked.hpp"
#include "common/error.hpp"

namespace quasar::play {

std::vector<RobotOption> robot_options(const synth::Strategy& strategy, const Position& p) {
  std::vector<RobotOption> out;
  const std::vector<std::uint32_t> allowed = strategy.allowed(p);
  for (const synth::Action& a : strategy.actions(p)) {
    RobotOption o;
    o.op = a.op;
    o.cost = a.cost;
    o.optimal = std::find(allowed.begin(), allowed.end(), a.op) != allowed.end();
    o.value = strategy.action_value(a.cost, strategy.successors(p, a.op));
    out.push_back(o);
  }
  return out;
}

std::vector<HumanOption> responses(const synth::Strategy& strategy, const Position& p,
                                   std::uint32_t op) {
  return strategy.successors(p, op);
}

namespace {

/// The deterministic robot choice: the first action the strategy allows (its tie-break
/// order) among the enabled ones; nullopt when it allows none.
std::optional<std::size_t> default_choice(const synth::Strategy& strategy, const Position& at,
                                          std::span<const RobotOption> options) {
  for (std::uint32_t op : strategy.allowed(at))
    for (std::size_t i = 0; i < options.size(); ++i)
      if (options[i].op == op) return i;
  return std::nullopt;
}

Step make_step(const synth::Strategy& strategy, const Play& play,
               std::span<const RobotOption> options, std::size_t robot,
               const HumanOption& response) {
  Step s;
  s.before = play.current();
  s.value_before = strategy.value(s.before);
  for (const auto& o : options)
    if (o.optimal) s.optimal.push_back(o.op);
  std::sort(s.optimal.begin(), s.optimal.end());
  s.robot_op = options[robot].op;
  s.robot_value = options[robot].value;
  s.note = strategy.action_note(s.before, s.robot_op);
  s.cost = options[robot].cost;
  s.human_op = response.human_op;
  s.after = response.to;
  s.value_after = response.value;
  s.cost_so_far = add_checked(play.total_cost(), s.cost, "the play's cost");
  return s;
}

Play start(const synth::Strategy& strategy) {
  Play p;
  p.objective = strategy.objective();
  p.regret = p.objective == synth::Objective::regret;
  p.memory = strategy.memory_names();
  p.initial = strategy.initial();
  p.initial_value = strategy.value(p.initial);
  return p;
}

/// Checks before a robot turn; true (and p.end set) when the play is over.
bool over(const synth::Strategy& strategy, Play& p, std::span<const RobotOption> options,
          std::uint32_t max_steps) {
  if (strategy.accepting(p.current())) {
    p.finished = true;
    p.end = "task completed";
    const auto budget = strategy.budget();
    if (budget && *budget != dd::kInf && p.total_cost() > *budget) {
      p.over_budget = true;
      p.end += " past the budget " + std::to_string(*budget) + " (a loss)";
    }
    return true;
  }
  if (p.steps.size() >= max_steps) {
    p.end = "stopped after " + std::to_string(max_steps) + " steps";
    p.cut_off = true;
    return true;
  }
  if (!default_choice(strategy, p.current(), options)) {
    p.end = options.empty() ? "the robot has no action here" : strategy.stuck_reason();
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

std::optional<dd::Value> Play::play_regret() const {
  if (!regret || !finished) return std::nullopt;
  const synth::Memory& m = current().memory;  // (u, b)
  return m.word[0] - std::min<dd::Value>(m.word[0], m.word[1]);
}

std::vector<ResponseEffect> response_effects(std::span<const HumanOption> responses) {
  std::vector<ResponseEffect> out(responses.size());
  if (responses.empty()) return out;
  dd::Value base = responses.front().value;
  for (const auto& r : responses) base = std::min(base, r.value);
  for (const auto& r : responses)
    if (r.human_op == game::kNoMove) base = r.value;
  for (std::size_t i = 0; i < responses.size(); ++i) {
    const dd::Value v = responses[i].value;
    out[i].matters = v > base;
    out[i].by = !out[i].matters ? 0 : v == dd::kInf ? dd::kInf : v - base;
  }
  return out;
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

Play play_interactive(const synth::Strategy& strategy, PlayIo& io, const PlayOptions& opt) {
  Play p = start(strategy);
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
    const auto prev = robot_options(strategy, p.current());
    for (std::size_t i = 0; i < prev.size(); ++i)
      if (prev[i].op == op) robot = i;
    io.notice(PlayIo::Notice::undone, std::to_string(p.steps.size()));
    reshow = true;
  };
  while (true) {
    const std::vector<RobotOption> options = robot_options(strategy, p.current());
    if (!robot) {
      if (over(strategy, p, options, opt.max_steps)) return p;
      const std::size_t def = *default_choice(strategy, p.current(), options);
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
    const std::vector<HumanOption> resp = strategy.successors(p.current(), ro.op);
    if (resp.empty()) throw Error(ErrorKind::internal, "play: robot action without responses");
    if (all || reshow) {
      io.robot_turn(p, options, false, *robot, all);
      all = reshow = false;
    }
    io.human_turn(p, ro.op, resp);
    const auto c = ask(io, p, resp.size(), std::nullopt, "human");
    if (!c) return p;
    if (c->kind == PlayCommand::pick) {
      p.steps.push_back(make_step(strategy, p, options, *robot, resp[c->index]));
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

Play autoplay(const synth::Strategy& strategy, Human& human, std::uint32_t max_steps) {
  Play p = start(strategy);
  // Against a deterministic human the play is a function of the position: a position seen
  // twice repeats forever, so stop there instead of at max_steps (which may be 4e9 steps
  // of memory away).
  std::unordered_map<Position, std::size_t, synth::PositionHash> seen;  // -> step it began
  while (true) {
    const std::vector<RobotOption> options = robot_options(strategy, p.current());
    if (over(strategy, p, options, max_steps)) return p;
    if (human.deterministic()) {
      const auto [it, fresh] = seen.emplace(p.current(), p.steps.size());
      if (!fresh) {
        p.end = "the play cycles: step " + std::to_string(p.steps.size() + 1) +
                " is back at the position of step " + std::to_string(it->second + 1) +
                " and would repeat forever";
        p.cycled = true;
        return p;
      }
    }
    const std::size_t robot = *default_choice(strategy, p.current(), options);
    const std::vector<HumanOption> resp = strategy.successors(p.current(), options[robot].op);
    if (resp.empty()) throw Error(ErrorKind::internal, "play: robot action without responses");
    const std::size_t pick = human.respond(p.current(), options[robot].op, resp);
    if (pick >= resp.size())
      throw Error(ErrorKind::internal, "play: the human's pick is out of range");
    p.steps.push_back(make_step(strategy, p, options, robot, resp[pick]));
  }
}

Play autoplay(const synth::Strategy& strategy, HumanPolicy policy, std::uint64_t seed,
              std::uint32_t max_steps, double epsilon) {
  const auto human = make_human(policy, seed, epsilon);
  return autoplay(strategy, *human, max_steps);
}

namespace {

/// Half-width of the 95% confidence interval of a mean (normal approximation).
double mean_ci95(double sum, double sum_sq, std::uint64_t n) {
  if (n < 2) return 0;
  const double mean = sum / double(n);
  const double var = std::max(0.0, (sum_sq - double(n) * mean * mean) / double(n - 1));
  return 1.96 * std::sqrt(var / double(n));
}

}  // namespace

SimulationStats simulate(const synth::Strategy& strategy, HumanPolicy policy, std::uint64_t runs,
                         std::uint64_t seed, std::uint32_t max_steps, double epsilon) {
  SimulationStats st;
  st.policy = policy;
  st.runs = runs;
  if (runs == 0) return st;
  double sum = 0, sum_sq = 0;
  const bool once = make_human(policy, seed, epsilon)->deterministic();
  for (std::uint64_t i = 0; i < (once ? 1 : runs); ++i) {
    const auto human = make_human(policy, seed + i, epsilon);
    const Play p = autoplay(strategy, *human, max_steps);
    const std::uint64_t times = once ? runs : 1;
    if (p.cut_off || p.cycled) st.cut_off += times;
    if (!p.finished || p.over_budget) continue;
    st.successes += times;
    const double c = double(p.total_cost());
    sum += c * double(times);
    sum_sq += c * c * double(times);
  }
  const double n = double(runs), k = double(st.successes);
  st.success_rate = k / n;
  // Wilson score interval at z = 1.96: its half-width.
  const double z = 1.96, z2 = z * z;
  st.success_rate_ci95 =
      z / (1 + z2 / n) * std::sqrt(st.success_rate * (1 - st.success_rate) / n + z2 / (4 * n * n));
  if (st.successes > 0) {
    st.mean_cost = sum / k;
    st.mean_cost_ci95 = mean_ci95(sum, sum_sq, st.successes);
  }
  return st;
}

std::string format_rollout(const game::Arena& arena, const game::ExplicitGame& game,
                           const Play& r) {
  std::ostringstream os;
  auto memory = [&](const Position& p) {
    std::string out;
    for (std::size_t i = 0; i < r.memory.size(); ++i)
      out += (i ? ", " : "") + r.memory[i] + " " + value_text(p.memory.word[i]);
    return out;
  };
  if (r.regret) {
    os << "initial " << format_state(arena, game, r.initial.game_state) << " (dfa "
       << r.initial.dfa_state << "): regret value " << value_text(r.initial_value) << "\n";
  } else {
    os << "initial " << format_state(arena, game, r.initial.game_state) << " (dfa "
       << r.initial.dfa_state << ", value " << value_text(r.initial_value) << ")\n";
  }
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const Step& s = r.steps[i];
    os << "step " << (i + 1) << ": " << format_state(arena, game, s.before.game_state) << " dfa "
       << s.before.dfa_state;
    if (r.regret) {
      // The regret memory by its meaning (u = utility so far, b = best alternative).
      os << " | utility " << s.before.memory.word[0] << ", best alternative "
         << value_text(s.before.memory.word[1]) << ", regret value " << value_text(s.value_before)
         << " | robot: " << format_op(arena, s.robot_op) << " (its best alternative "
         << value_text(s.note.value_or(dd::kInf)) << ") | human: " << format_op(arena, s.human_op)
         << "\n";
      continue;
    }
    if (!r.memory.empty()) os << " | " << memory(s.before);
    os << " | robot: " << format_op(arena, s.robot_op)
       << " | human: " << format_op(arena, s.human_op) << " | cost so far " << s.cost_so_far
       << "\n";
  }
  const Position& last = r.current();
  os << (r.finished ? "reached " : "ended at ") << format_state(arena, game, last.game_state)
     << ": " << r.end;
  if (r.regret) {
    os << ", utility " << last.memory.word[0] << ", best alternative "
       << value_text(last.memory.word[1]);
    if (auto reg = r.play_regret()) os << ", regret " << value_text(*reg);
  } else {
    os << ", total cost " << r.total_cost();
  }
  os << "\n";
  return os.str();
}

}  // namespace quasar::play
