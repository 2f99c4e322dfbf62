// `quasar solve GAME.json` and the admissible objectives' report (solve_game.hpp).
#include "cli/solve_game.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/settings.hpp"
#include "io/game_file.hpp"
#include "io/play_record.hpp"
#include "io/report.hpp"
#include "synth/admissible_check.hpp"

namespace quasar::cli {
namespace {

using nlohmann::json;

std::string opt_text(const json& v, bool budgeted) {
  if (!v.is_null()) return v.dump();
  return budgeted ? "none within the budget" : "none (the task cannot be forced)";
}

/// Human-readable lines of an admissible result JSON (admissible_json).
std::string admissible_text(const json& j, bool by_state) {
  std::ostringstream os;
  if (j["budget"].is_null())
    os << "objective:   " << j["objective"].get<std::string>()
       << " (ranking refined: winning-cooperative, safe-admissible, hopeful-admissible; no "
          "budget)\n";
  else
    os << "objective:   " << j["objective"].get<std::string>() << " (budget "
       << j["budget"].get<std::int64_t>() << ")\n";
  const bool budgeted = !j["budget"].is_null();
  os << "value:       " << opt_text(j["value"], budgeted) << " (adversarial)\n";
  os << "coop value:  " << opt_text(j["coop_value"], budgeted) << "\n";
  if (!j["exists"].get<bool>()) {
    os << "strategy:    none: no strategy finishes within the budget against every human\n";
    return os.str();
  }
  os << "positions:   " << j["admissible"]["positions"] << ", allowed moves "
     << j["admissible"]["allowed"] << "\n";
  if (j.contains("regions"))
    os << "regions:     " << j["regions"]["winning"] << " winning, " << j["regions"]["safe"]
       << " safe, " << j["regions"]["hopeful"] << " hopeful, " << j["regions"]["losing"]
       << " losing (reachable states)\n";
  else if (j["graph_of_utility"]["states"].is_null())
    os << "unrolled:    not counted (--count-graphs)\n";
  else
    os << "unrolled:    " << j["graph_of_utility"]["states"] << " states, "
       << j["graph_of_utility"]["edges"] << " edges (state, cost so far <= budget)\n";
  if (by_state)
    for (const auto& [state, to] : j["admissible_by_state"].items()) {
      os << "  " << state << " ->";
      for (const auto& t : to) os << " " << t.get<std::string>();
      os << "\n";
    }
  return os.str();
}

}  // namespace

int solve_game_file(const std::string& path, const GameSolveArgs& args, const CLI::App& app) {
  for (const char* opt :
       {"--domain",       "--problem", "--task",        "--alias",   "--set",
        "--fact",         "--turns",   "--human-bound", "--engine",  "--tr",
        "--algorithm",    "--rollout", "--simulate",    "--epsilon", "--html",
        "--strategy-out", "--explain", "--all-optimal", "--product", "--explicit-store"})
    if (app.count(opt) > 0)
      throw Error(ErrorKind::usage, std::string(opt) + " does not apply to a game file (" + path +
                                        " is " + io::kGameFormat + ")");
  const auto t0 = std::chrono::steady_clock::now();
  const game::TurnGame game = io::read_game_file(path);
  io::GameSolveOptions o;
  o.objective = args.objective.empty() ? settings::Objective::minmax
                                       : settings::parse<settings::Objective>(args.objective);
  o.budget = args.budget;
  o.reg_factor = args.reg_factor;
  o.deadline = args.deadline;
  if (args.refined) o.ranking = synth::AdmissibleRanking::refined;
  json j = io::solve_game_json(game, o);
  const bool admissible = settings::is_admissible(o.objective);
  std::optional<synth::AdmissibleCheck> check;
  if (args.verify && !admissible)
    throw Error(ErrorKind::usage, "--verify on a game file checks the admissible objectives");
  if (args.verify) {
    // Re-solve to get the strategy itself (the JSON holds it too; the checker reads the
    // engine's structure, not its printout).
    synth::AdmissibleOptions ao;
    ao.objective = io::admissible_objective(o.objective);
    ao.ranking = o.ranking;
    if (!j["budget"].is_null()) ao.budget = j["budget"].get<std::int64_t>();
    ao.deadline = o.deadline;
    const auto r = synth::solve_admissible(game, ao);
    check = args.refined ? synth::check_refined(game, r.strategy, o.deadline)
                         : synth::check_admissible(game, ao.objective, ao.budget, false, r.strategy,
                                                   o.deadline);
    j["verified"] = check->ok;
    j["verify_message"] = check->message;
  }
  j["time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.json) {
    std::cout << j.dump(-1) << std::endl;
  } else if (admissible) {
    std::cout << "game:        " << path << " (" << game.num_states() << " states, "
              << game.num_edges() << " edges)\n"
              << admissible_text(j, true);
    if (check)
      std::cout << "verified:    " << (check->ok ? "yes" : "NO") << " (" << check->message << ")\n";
  } else {
    std::cout << "game:        " << path << " (" << game.num_states() << " states, "
              << game.num_edges() << " edges)\n"
              << "objective:   " << j["objective"].get<std::string>() << "\n"
              << "value:       "
              << (j["value"].is_null() ? std::string("no winning strategy") : j["value"].dump())
              << "\niterations:  " << j["iterations"] << "\n";
  }
  if (check && !check->ok) {
    std::cerr << "quasar: internal error: strategy verification failed: " << check->message << "\n";
    return 1;
  }
  if (admissible) return j["exists"].get<bool>() ? 0 : 2;
  return j["winning"].get<bool>() ? 0 : 2;
}

int report_admissible_run(const io::RunResult& run, const AdmissibleRunArgs& args,
                          const Deadline& deadline) {
  const bool json_out = args.json, verify = args.verify;
  const auto& r = *run.admissible;
  const WrittenOutputs written =
      run.playable() ? write_strategies(args.out, run, nullptr, deadline) : WrittenOutputs{};
  const PlayResults plays = run_plays(args.plays, run);
  if (!args.html.empty() && run.playable()) {
    const auto policy = args.plays.rollout.value_or(play::HumanPolicy::adversarial);
    write_file_atomic(args.html, io::play_html(io::autoplay_json(run, policy, args.plays.seed,
                                                                 args.plays.max_steps)));
  }
  // The one result JSON of a run (engine_choice and warnings included, as for every objective).
  json j = io::result_json(run);
  json times = json::object();
  for (const auto& [k, v] : run.times) times[k] = v;
  j["times"] = times;
  j["time_s"] = run.total_seconds();
  std::optional<synth::AdmissibleCheck> check;
  if (verify) {
    check = r.ranking == synth::AdmissibleRanking::refined
                ? synth::check_refined(*run.turn_game, r.strategy)
                : synth::check_admissible(*run.turn_game, r.objective, r.budget, false, r.strategy);
    j["verified"] = check->ok;
    j["verify_message"] = check->message;
  }
  if (json_out) {
    put_plays(j, plays, args.plays, run);
    std::cout << j.dump(-1) << std::endl;
  } else {
    std::cout << (run.scenario.name.empty() ? "" : "scenario:    " + run.scenario.name + "\n")
              << admissible_text(j, false) << "product:     " << j["product"]["states"]
              << " states (turn game " << j["product"]["turn_game_states"] << " states)\n"
              << "time:        total " << std::fixed << std::setprecision(3) << run.total_seconds()
              << "s\n";
    if (check)
      std::cout << "verified:    " << (check->ok ? "yes" : "NO") << " (" << check->message << ")\n";
    for (const auto& f : written.written) std::cout << "strategy:    written to " << f << "\n";
    if (!args.html.empty() && run.playable())
      std::cout << "replay page: written to " << args.html << "\n";
    if ((args.plays.rollout || args.plays.simulate > 0) && !run.playable())
      std::cout << "rollout:     none (no strategy wins within the budget)\n";
    std::cout << plays_text(plays, args.plays, run);
  }
  for (const auto& f : written.failed) std::cerr << "quasar: " << f << "\n";
  const bool unfinished = report_unfinished(plays, args.plays, run.scenario.objective);
  if (check && !check->ok) {
    std::cerr << "quasar: internal error: strategy verification failed: " << check->message << "\n";
    return 1;
  }
  if (!written.failed.empty()) return 1;
  if (!r.exists) return 2;
  return unfinished ? 3 : 0;
}

}  // namespace quasar::cli
