// quasar::io PRISM export of the stochastic human's model: the reachable product under
// the human's distribution is a Markov decision process (the robot is the only player).
//
// Language form (`quasar export --format prism` with --human-model stochastic): `mdp`, one
// module, variable s (product state; accepting states s >= A), one command per robot
// choice  [r_<op>_<n>] s=p -> p1:(s'=t1) + p2:(s'=t2) + ...;  with exact fractions,
// reward structure "cost" on the robot's labels, label "goal". Queries:
//   Rmin=? [ F "goal" ]   the least expected energy (--objective expected)
//   Pmax=? [ F "goal" ]   with a budget B (--budget): the model then has a second
//                         variable e (energy spent, [0..B]); a choice is enabled only
//                         while e + cost <= B, so this is --objective probability.
// Explicit form (`--format prism-explicit --out DIR`): DIR/model.tra (choices: "s c t p"),
// .sta (the state's product state, game state and DFA state), .lab (init, goal) and
// .trew (the cost of each choice), for PRISM's -importtrans/-importstates/-importlabels/
// -importtransrewards with -mdp.
#pragma once

#include <optional>
#include <string>

#include "io/pipeline.hpp"

namespace quasar::io {

/// The PRISM `mdp` of a run's stochastic model (its product and MDP), optionally unrolled
/// over the energy spent up to `budget`.
std::string prism_mdp_model(const RunResult& run, std::optional<std::int64_t> budget);

/// The explicit files of a run's MDP, by file suffix ("tra", "sta", "lab", "trew").
std::vector<std::pair<std::string, std::string>> prism_explicit_files(const RunResult& run);

}  // namespace quasar::io
