// quasar::io explicit games as input: the `quasar-game/1` JSON format (docs/formats.md)
// and the solve report of such a game for every objective.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/limits.hpp"
#include "common/settings.hpp"
#include "game/turn_game.hpp"
#include "synth/admissible.hpp"

namespace quasar::io {

inline constexpr const char* kGameFormat = "quasar-game/1";
inline constexpr const char* kAdmissibleResultFormat = "quasar-admissible-result/1";

/// Whether a parsed JSON document is a game file: "format" is "quasar-game/1", or there is
/// no "format" key and there are "states" and "edges" (the reference toy games).
bool is_game_json(const nlohmann::json& j);
/// Whether the file at `path` parses as JSON and is a game file (false if unreadable or
/// not JSON: the caller's own reader then reports the problem).
bool is_game_file(const std::string& path);

/// Error(input) naming `source` and the key (states[2].player, edges[0].weight, ...) for
/// a wrong type, a missing key, an unknown key, a duplicate or unknown state name, a
/// negative, non-integer or too large (> 2^40) weight, no or several initial states, or
/// "accepting" lists that disagree with the states' flags.
game::TurnGame parse_game_json(const nlohmann::json& j, const std::string& source);
/// A quasar-game/1 file, or (path ending in ".tra") PRISM-games' explicit turn-based SMG:
/// read_prism_game.
game::TurnGame read_game_file(const std::string& path);
/// PRISM-games' explicit files of a turn-based SMG with 2 players: FILE.tra ("N:2 C T",
/// then "s:p c t 1 [action]"; player 0 the robot, 1 the human; deterministic choices
/// only), FILE.trew (choice costs "s c t r", non-negative integers; absent lines cost 0)
/// and FILE.lab (labels "init" — one state — and "goal" — the targets). Error(input) with
/// file:line for anything else.
game::TurnGame read_prism_game(const std::string& tra_path);

struct GameSolveOptions {
  settings::Objective objective = settings::Objective::minmax;
  std::optional<std::int64_t> budget;
  std::string reg_factor;  ///< B = ceil(F × min budget) when no budget is given
  synth::AdmissibleBackend backend = synth::AdmissibleBackend::fast;
  /// refined: --objective admissible only, no budget (a budget option is an error).
  synth::AdmissibleRanking ranking = synth::AdmissibleRanking::plain;
  bool best_effort_qualitative = false;
  bool list_positions = true;  ///< "admissible": the positions, or only their count
  Deadline deadline;
};

/// The engine's objective for an admissible objective (Error(internal) for another).
synth::AdmissibleObjective admissible_objective(settings::Objective objective);

/// The budget an admissible run uses: options.budget, else ceil(F × min budget) with F =
/// reg_factor (default 1.25). Error(usage) when neither applies (no min budget: the robot
/// cannot always finish — give --budget).
std::int64_t game_budget(const game::TurnGame& game, const GameSolveOptions& options);

/// The report of solving a game file (docs/formats.md): minmax / coop / qual: value,
/// winning, values and optimal successors per state; admissible objectives: value,
/// coop_value, budget, admissible, admissible_by_state, graph_of_utility, iterations.
nlohmann::json solve_game_json(const game::TurnGame& game, const GameSolveOptions& options);

/// The JSON of an admissible result (the admissible objectives' part of solve_game_json).
nlohmann::json admissible_json(const game::TurnGame& game, const synth::AdmissibleResult& r,
                               bool list_positions);

}  // namespace quasar::io
