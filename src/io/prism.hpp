// quasar::io PRISM-games export — the reachable product game as a turn-based stochastic
// game (`smg`) in the PRISM language, targeting PRISM-games 3.2 (docs/formats.md).
//
// Labels are injective by construction (prism_label); the comment lines carry no control
// characters. Model: one module `game` with two variables, s (product state, renumbered so that the
// accepting states are s >= A) and c (the robot's pending choice; c = C means "the robot's
// turn"). Robot choice k at product state p is the command
//   [r_<op>_<n>] c=C & s=p -> (c'=k);
// and each human response of choice k is
//   [h_<op>_<n>|h_pass] c=k -> (s'=target) & (c'=C);
// Player robot owns every r_ label (plus r_done / r_stuck, the self-loops of accepting and
// dead-end states); player human owns every h_ label. Reward structure "cost" charges each
// r_<op> its operator's cost; label "goal" = s >= A. Then
//   <<robot>> R{"cost"}min=? [ F "goal" ]
// is the min budget (infinity when the human can prevent the task).
#pragma once

#include <string>

#include "game/arena.hpp"
#include "game/explicit_game.hpp"
#include "io/pipeline.hpp"

namespace quasar::io {

inline constexpr const char* kPrismGamesVersion = "PRISM-games 3.2";

/// The label of an action of `player` ('r' robot, 'h' human): "<player>_<name>_<key>",
/// where <name> is the action's letters and digits (other runs of bytes: '_') and `key`
/// (digits, maybe "x" and digits; never '_') is the exporter's unique number of the action.
/// Everything after the last '_' is the key, so distinct (player, key) pairs give distinct
/// labels whatever the names, and no label ends like r_done, r_stuck or h_pass.
std::string prism_label(char player, const std::string& name, const std::string& key);

/// The PRISM-games model text of a product game; `header` is copied into the leading
/// comment (one "// " line per line).
std::string prism_model(const game::Arena& arena, const game::ProductGame& product,
                        const std::string& header = {});

/// The model of a run's reachable product (built here if the run solved another product
/// domain or symbolically); the header names the scenario, the task and quasar's value.
std::string prism_model(const RunResult& run);

}  // namespace quasar::io
