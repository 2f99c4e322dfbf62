// Strategy files and lost-game explanations of `quasar solve` (see solve_outputs.hpp).
#include "cli/solve_outputs.hpp"

#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "io/play_record.hpp"
#include "io/report.hpp"
#include "io/strategy_writer.hpp"
#include "play/rollout.hpp"

namespace quasar::cli {
namespace {

bool is_dot(const std::string& path) {
  return path.size() > 4 && path.substr(path.size() - 4) == ".dot";
}

}  // namespace

void add_output_options(CLI::App* app, OutputArgs& a) {
  app->add_option("--strategy-out", a.strategy_out,
                  "Write the strategy to FILE: DOT if it ends in .dot, else JSON (repeatable, "
                  "one file per format). In a lost game: the human's counter-strategy");
  app->add_option("--dot-max-states", a.dot_max_states,
                  "Largest strategy written as DOT (default 400); a larger one is reported and "
                  "skipped, the rest of the run is kept");
}

void check_outputs(const OutputArgs& a) {
  int dots = 0, jsons = 0;
  for (const auto& p : a.strategy_out) {
    check_output_path(p, "--strategy-out");
    (is_dot(p) ? dots : jsons)++;
  }
  if (dots > 1 || jsons > 1)
    throw Error(ErrorKind::usage,
                "--strategy-out: at most one JSON file and one DOT file (.dot) per run");
}

LostGame explain_lost(io::RunResult& r, const Deadline& deadline, bool conjuncts) {
  if (!r.game) {
    game::ExploreOptions eo;
    eo.deadline = deadline;
    r.game = std::make_shared<game::ExplicitGame>(game::explore(r.arena, eo));
  }
  LostGame out;
  out.strategy = play::counter_strategy(*r.game, r.dfa_view, *r.solution, 0, deadline);
  out.play = play::counter_play(out.strategy);
  io::ExplainOptions eo;
  eo.conjuncts = conjuncts;
  eo.deadline = deadline;
  out.explanation = io::explain_lost_game(r, eo);
  return out;
}

nlohmann::json counter_play_json(const io::RunResult& r, const play::CounterPlay& play) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : play.steps)
    steps.push_back({{"state", play::format_state(r.arena, *r.game, s.before.game_state)},
                     {"robot", play::format_op(r.arena, s.robot_op)},
                     {"human", play::format_op(r.arena, s.human_op)},
                     {"robot_choices", s.robot_choices}});
  nlohmann::json j{{"steps", steps}, {"end", play.end}};
  if (play.end == "cycle") j["cycle_to"] = play.cycle_to;
  return j;
}

WrittenOutputs write_strategies(const OutputArgs& a, const io::RunResult& r, const LostGame* lost,
                                const Deadline& deadline) {
  WrittenOutputs w;
  if (a.strategy_out.empty()) return w;
  std::optional<play::Outcome> outcome;
  std::unique_ptr<synth::Strategy> strategy;
  if (!lost) {
    strategy = io::run_strategy(r);
    outcome = play::strategy_outcome(*strategy, 0, deadline);
  }
  for (const auto& path : a.strategy_out) {
    std::string text;
    try {
      if (is_dot(path))
        text = lost ? io::counter_strategy_dot(r.arena, *r.game, lost->strategy, a.dot_max_states)
                    : io::strategy_dot(r.arena, *r.game, *outcome, *strategy, a.dot_max_states);
      else
        text = (lost ? io::counter_strategy_file_json(r, lost->strategy, lost->explanation)
                     : io::strategy_json(r.arena, *r.game, *outcome, *strategy))
                   .dump(1, ' ', false, nlohmann::json::error_handler_t::replace) +
               "\n";
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::usage) throw;
      w.failed.push_back(path + ": not written: " + e.message());
      continue;
    }
    deadline.check("output");
    io::write_file_atomic(path, text);
    w.written.push_back(path);
  }
  return w;
}

PlayResults run_plays(const PlayRequest& q, const io::RunResult& r) {
  PlayResults out;
  if (!r.playable() || (!q.rollout && q.simulate == 0)) return out;
  const auto strategy = io::run_strategy(r);
  if (q.rollout)
    out.rollout = play::autoplay(*strategy, *q.rollout, q.seed, q.max_steps, q.epsilon);
  if (q.simulate > 0)
    for (const auto h : {play::HumanPolicy::adversarial, play::HumanPolicy::cooperative,
                         play::HumanPolicy::random, play::HumanPolicy::epsilon_greedy})
      out.simulation.push_back(
          play::simulate(*strategy, h, q.simulate, q.seed, q.max_steps, q.epsilon));
  return out;
}

void put_plays(nlohmann::json& j, const PlayResults& plays, const PlayRequest& q,
               const io::RunResult& r) {
  if (plays.rollout)
    j["rollout"] = io::rollout_json(r.arena, *r.game, *plays.rollout, *q.rollout, q.seed);
  if (!plays.simulation.empty())
    j["simulation"] = io::simulation_json(plays.simulation, q.seed, q.epsilon);
}

std::string plays_text(const PlayResults& plays, const PlayRequest& q, const io::RunResult& r) {
  std::ostringstream os;
  if (plays.rollout)
    os << "\nrollout (" << play::to_string(*q.rollout) << " human):\n"
       << play::format_rollout(r.arena, *r.game, *plays.rollout);
  if (!plays.simulation.empty()) {
    os << "\nsimulation (" << q.simulate << " plays per human type, seed " << q.seed << ", epsilon "
       << q.epsilon << "; 95% confidence half-widths):\n";
    for (const auto& s : plays.simulation) {
      os << "  " << std::left << std::setw(15) << play::to_string(s.policy) << std::right
         << " success " << std::fixed << std::setprecision(3) << s.success_rate << " ± "
         << s.success_rate_ci95 << ", mean cost ";
      if (s.mean_cost)
        os << std::setprecision(2) << *s.mean_cost << " ± " << *s.mean_cost_ci95;
      else
        os << "-";
      if (s.cut_off) os << " (" << s.cut_off << " cut off)";
      os << "\n";
    }
  }
  return os.str();
}

bool report_unfinished(const PlayResults& plays, const PlayRequest& q, synth::Objective objective) {
  if (!plays.rollout || plays.rollout->finished) return false;
  const play::Play& roll = *plays.rollout;
  std::cerr << "quasar: the " << play::to_string(*q.rollout) << " play did not finish the task"
            << (roll.cycled ? "" : " within " + std::to_string(q.max_steps) + " steps") << " ("
            << roll.end << ")"
            << (objective == synth::Objective::coop
                    ? "; a cooperative strategy finishes only with a helping human"
                    : "")
            << "\n";
  return true;
}

std::string time_line(const io::RunResult& r) {
  std::ostringstream os;
  os << "time:        ";
  for (const auto& [k, v] : r.times)
    os << k << " " << std::fixed << std::setprecision(3) << v << "s, ";
  os << "total " << std::fixed << std::setprecision(3) << r.total_seconds() << "s\n";
  return os.str();
}

std::string verified_line(bool ok, const std::string& message) {
  return std::string("verified:    ") + (ok ? "yes" : "NO") + " (" + message + ")\n";
}

}  // namespace quasar::cli
