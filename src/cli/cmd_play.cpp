// `quasar play` — solve a scenario, then play it: the person (or a script on stdin or
// --script) answers for the human, the robot follows the strategy. The loop is
// play::play_interactive; this file only renders its events as text and reads lines.
// Exit: 0 played (finished or quit), 2 no winning strategy, 3 cut off by --max-steps, 1 error.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/progress.hpp"
#include "cli/resources.hpp"
#include "cli/world_options.hpp"
#include "common/checked.hpp"
#include "common/error.hpp"
#include "io/pipeline.hpp"
#include "io/play_record.hpp"
#include "io/strategy_writer.hpp"
#include "play/play.hpp"

namespace quasar::cli {
namespace {

struct PlayArgs {
  WorldArgs world;
  SolverArgs solver;
  std::string script, record, html;
  bool choose_robot = false;
  std::uint32_t max_steps = 1000;
  std::int64_t budget = 0;
  std::string reg_factor;
  LimitArgs limits;
};

/// Renders the loop's events on `out` and reads lines from `in`; lines read from a script
/// are echoed after the prompt so a transcript reads like a session.
class TextIo : public play::PlayIo {
 public:
  TextIo(const io::RunResult& r, std::istream& in, std::ostream& out, bool echo)
      : r_(r), in_(in), out_(out), echo_(echo) {}

  void robot_turn(const play::Play& p, std::span<const play::RobotOption> options, bool choosing,
                  std::size_t chosen, bool all) override {
    const play::Position& at = p.current();
    out_ << "\n-- step " << (p.steps.size() + 1) << " --  cost so far " << p.total_cost()
         << ", DFA state " << at.dfa_state << ", value "
         << value_text(p.steps.empty() ? p.initial_value : p.steps.back().value_after);
    if (p.regret) {
      out_ << " (regret), u " << at.memory.word[0] << ", b " << value_text(at.memory.word[1]);
    } else {
      // Other memories (admissible: cost, promise, lock) by their names.
      for (std::size_t i = 0; i < p.memory.size(); ++i)
        out_ << (i ? ", " : " (") << p.memory[i] << " " << value_text(at.memory.word[i])
             << (i + 1 == p.memory.size() ? ")" : "");
    }
    out_ << "\n   " << io::state_summary(r_.arena, *r_.game, at.game_state) << "\n";
    if (all || choosing) {
      out_ << "   robot actions (value; * = optimal):\n";
      for (std::size_t i = 0; i < options.size(); ++i)
        out_ << "   " << (choosing ? std::to_string(i + 1) + ") " : "  ")
             << (options[i].optimal ? "* " : "  ") << op(options[i].op) << "  [cost "
             << options[i].cost << ", value " << value_text(options[i].value) << "]"
             << (i == chosen ? "  <- default" : "") << "\n";
    } else {
      out_ << "   robot's optimal actions:";
      for (const auto& o : options)
        if (o.optimal) out_ << " " << op(o.op) << " [" << value_text(o.value) << "]";
      out_ << "\n";
    }
    if (choosing) {
      prompt_ = "robot action (number or name, Enter = default, u, q, ?)> ";
      n_ = options.size();
      names_.clear();
      for (const auto& o : options) names_.push_back(op(o.op));
    } else {
      out_ << "   robot plays " << op(options[chosen].op) << " (cost " << options[chosen].cost
           << ")\n";
    }
  }
  void human_turn(const play::Play&, std::uint32_t,
                  std::span<const play::HumanOption> resp) override {
    out_ << "   human's responses:\n";
    for (std::size_t i = 0; i < resp.size(); ++i)
      out_ << "   " << (i + 1) << ") " << op(resp[i].human_op) << "  [value then "
           << value_text(resp[i].value) << "]\n";
    names_.clear();
    for (const auto& r : resp) names_.push_back(op(r.human_op));
    prompt_ = "human response (" +
              (resp.size() == 1 ? std::string("1") : "1-" + std::to_string(resp.size())) +
              ", u, q, ?, a)> ";
    n_ = resp.size();
    resp_.assign(resp.begin(), resp.end());
  }
  void notice(Notice kind, std::string_view detail) override {
    switch (kind) {
      case Notice::bad_input:
        out_ << "   '" << detail << "' is not a choice here: type a number from 1 to " << n_
             << ", or ? for help\n";
        break;
      case Notice::help:
        out_ << "   commands: a number from the list; p = pass (human turn); u = undo the last "
                "step; q = quit; a = show every robot action with its value; ? = this help"
             << (detail == "robot" ? "; Enter = the robot's default choice" : "") << "\n";
        if (detail == "human") explain_responses();
        break;
      case Notice::undone:
        out_ << "   undone: back to step " << (std::stoul(std::string(detail)) + 1) << "\n";
        break;
      case Notice::nothing_to_undo:
        out_ << "   nothing to undo\n";
        break;
    }
  }
  /// Which of the listed responses matter (raise the robot's value over passing).
  void explain_responses() {
    const auto fx = play::response_effects(resp_);
    out_ << "   which responses matter (raise the robot's value over passing):\n";
    for (std::size_t i = 0; i < resp_.size(); ++i)
      out_ << "   " << (i + 1) << ") " << op(resp_[i].human_op) << ": "
           << (!fx[i].matters         ? std::string("does not matter")
               : fx[i].by == dd::kInf ? std::string("matters: the robot can no longer win")
                                      : "matters: +" + std::to_string(fx[i].by))
           << "\n";
  }
  std::optional<std::string> read_line() override {
    out_ << prompt_ << std::flush;
    std::string line;
    if (!std::getline(in_, line)) {
      out_ << "\n";
      return std::nullopt;
    }
    if (echo_) out_ << line << "\n";
    // An action's name ("transit(b0,l0,else)", spaces ignored) picks it as its number does.
    std::string bare;
    for (char c : line)
      if (c != ' ' && c != '\t' && c != '\r') bare += c;
    for (std::size_t i = 0; i < names_.size() && !bare.empty(); ++i)
      if (names_[i] == bare) return std::to_string(i + 1);
    return line;
  }

 private:
  std::string op(std::uint32_t o) const { return play::format_op(r_.arena, o); }
  const io::RunResult& r_;
  std::istream& in_;
  std::ostream& out_;
  bool echo_;
  std::string prompt_ = "> ";
  std::size_t n_ = 0;
  std::vector<play::HumanOption> resp_;  ///< the responses listed at the last human turn
  std::vector<std::string> names_;       ///< the choices' names at the current prompt
};

int run_play(const PlayArgs& a, CLI::App* app) {
  io::Scenario sc = world_scenario(a.world, *app, TaskUse::required);
  apply_solver_options(a.solver, *app, sc);
  // The budget of regret and admissible objectives, as `solve` reads it.
  apply_budget_options(a.budget, a.reg_factor, *app, sc);
  if (app->count("--reg-factor") > 0 && a.reg_factor.empty())
    throw Error(ErrorKind::usage, "--reg-factor: empty value (give a decimal >= 1, e.g. 1.25)");
  // Checked before the play: an interactive session must not end in "cannot write".
  check_run_files({{a.record, "--record"}, {a.html, "--html"}}, [&] {
    auto in = scenario_inputs(sc);
    in.emplace_back(a.script, "--script");
    return in;
  }());
  std::ifstream script;
  if (!a.script.empty()) {
    script.open(a.script);
    if (!script) throw Error(ErrorKind::io, "cannot read script '" + a.script + "'");
  }
  io::RunOptions ro;
  ro.deadline = apply_limits(a.limits, *app);
  ro.node_limit = a.limits.node_limit;
  ro.verify = false;
  ro.threads = solver_threads(a.solver);
  ro.need_explicit_game = true;
  StderrProgress progress;
  ro.progress = &progress;
  std::unique_ptr<io::RunResult> r = io::run_pipeline(sc, ro);
  print_warnings(io::world_warnings(r->arena));
  print_warnings(r->notes);  // what resolving the settings changed
  print_engine_choice(*r);
  std::cout << (sc.name.empty() ? std::string("quasar play") : sc.name) << "\n"
            << "task " << sc.task << "; objective " << io::to_string(sc.objective);
  if (r->regret) {
    const auto& rep = r->regret->report();
    std::cout << ", regret " << value_text(rep.regret) << " (budget " << value_text(rep.budget)
              << ", min budget " << value_text(rep.min_budget) << ")\n";
  } else if (r->admissible) {
    const auto& adm = *r->admissible;
    std::cout << ", value " << (adm.value ? std::to_string(*adm.value) : std::string("inf"))
              << ", cooperative value "
              << (adm.coop_value ? std::to_string(*adm.coop_value) : std::string("inf"))
              << " (budget " << adm.budget << ")\n";
  } else {
    std::cout << ", value " << value_text(r->solution->initial_value()) << "\n";
  }
  if (!r->playable()) {
    std::cout << (r->arena.human_ops.empty()
                      ? "no winning strategy: no play reaches the task (the human has no "
                        "action here)\n"
                      : "no winning strategy: the human can always prevent the task\n");
    return 2;
  }
  auto strategy = io::run_strategy(*r);
  std::cout << "You play the human; the robot follows its strategy"
            << (strategy->permissive()
                    ? " (among the actions it allows: " + strategy->tie_break() + ")"
                    : "")
            << ". ? for help.\n";
  const bool from_script = !a.script.empty();
  TextIo tio(*r, from_script ? static_cast<std::istream&>(script) : std::cin, std::cout,
             from_script);
  play::PlayOptions po;
  po.choose_robot = a.choose_robot;
  po.max_steps = a.max_steps;
  const play::Play p = play::play_interactive(*strategy, tio, po);

  const std::string steps =
      std::to_string(p.steps.size()) + (p.steps.size() == 1 ? " step" : " steps");
  std::cout << "\n"
            << (p.finished  ? "task completed after " + steps
                : p.cut_off ? "play cut off by --max-steps after " + steps
                            : "play ended: " + p.end + " after " + steps)
            << ": total cost " << p.total_cost() << "\n";
  if (auto reg = p.play_regret()) std::cout << "regret of this play: " << value_text(*reg) << "\n";
  if (!a.record.empty() || !a.html.empty()) {
    const auto j = io::play_json(*r, p);
    if (!a.record.empty()) {
      io::write_file_atomic(a.record, j.dump(1) + "\n");
      std::cout << "play written to " << a.record << "\n";
    }
    if (!a.html.empty()) {
      io::write_file_atomic(a.html, io::play_html(j));
      std::cout << "replay page written to " << a.html << "\n";
    }
  }
  // Cut off by --max-steps: exit 3, as a rollout of `solve` that does not finish.
  return p.cut_off ? 3 : 0;
}

}  // namespace

Command register_play(CLI::App& root) {
  auto args = std::make_shared<PlayArgs>();
  CLI::App* app = root.add_subcommand(
      "play", "Solve a scenario, then play the human against the robot's strategy");
  add_world_options(app, args->world, TaskUse::required);
  add_solver_options(app, args->solver);
  app->add_option("--script", args->script,
                  "Read the answers from FILE (one per line) instead of standard input");
  app->add_flag("--choose-robot", args->choose_robot,
                "Pick the robot's actions too, by number or name (Enter = the strategy's choice)");
  app->add_option("--record", args->record, "Write the play as JSON (what quasar view reads)");
  app->add_option("--html", args->html, "Write the replay page of the play");
  app->add_option("--max-steps", args->max_steps,
                  "Stop after this many steps (default 1000); a play cut off there exits 3")
      ->check(integer_range(0, UINT32_MAX));
  app->add_option("--budget", args->budget,
                  "Regret and admissible objectives: the budget B (as `solve --budget`)")
      ->check(integer_range(0, io::kMaxBudget));
  app->add_option("--reg-factor", args->reg_factor,
                  "Regret and admissible objectives: B = ceil(F x min budget) (default 1.25)");
  add_limit_options(app, args->limits, true);
  return Command{app, [args, app] { return run_play(*args, app); }};
}

}  // namespace quasar::cli
