// quasar::io symmetry run — the pipeline's use of symmetry reduction (game/symmetry.hpp):
// which runs it applies to, the quotient's exploration, the real-state solution and the
// report's "symmetry" object.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "game/explicit_game.hpp"
#include "game/symmetry.hpp"

namespace quasar::io {

struct RunResult;
struct RunOptions;

/// What a run's symmetry reduction did (RunResult::symmetry; set when the mode is not off).
struct SymmetryInfo {
  game::SymmetryMode mode = game::SymmetryMode::off;
  /// The classes found (object names); the reduction ran iff `symmetry` is set.
  std::vector<std::vector<std::string>> orbits;
  std::shared_ptr<const game::Symmetry> symmetry;
  /// The quotient game of graph-store rows (the compact row keeps its own in RunResult::compact).
  std::shared_ptr<game::ExplicitGame> quotient;
  std::uint64_t states_after = 0;              ///< game states solved
  std::optional<std::uint64_t> states_before;  ///< real game states, when it was explored
  std::uint64_t product_states_after = 0;
  double detect_seconds = 0;
};

/// Decides and detects (after the DFA, before exploration): sets r.symmetry when the mode
/// is not off and returns the symmetry to solve with (null: none found, or the row is not
/// an explicit min-max / cooperative / qualitative one; `on` then adds a note saying why).
std::shared_ptr<const game::Symmetry> prepare_symmetry(RunResult& r, const RunOptions& opt);

/// After the solve: the quotient's sizes, the solution read on real states, and — when the
/// real game was explored (verification, plays) — its size and the check that every real
/// state's representative is a state of the quotient. False when that check fails (the
/// pipeline then solves without the reduction).
bool finish_symmetry(RunResult& r);

/// The "symmetry" object of the result JSON (docs/formats.md).
nlohmann::json symmetry_json(const SymmetryInfo& s);

}  // namespace quasar::io
