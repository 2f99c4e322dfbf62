// The PRISM-games model of a run (see prism.hpp). Apart from prism.cpp, so that the
// exporter itself needs only the game module (the PRISM fuzzer links nothing more).
#include <sstream>

#include "common/error.hpp"
#include "io/prism.hpp"
#include "io/scenario.hpp"

namespace quasar::io {

std::string prism_model(const RunResult& r) {
  if (!r.game) throw Error(ErrorKind::usage, "PRISM export needs the explicit game");
  // Always the reachable product: the run may have solved on every (s, z) pair.
  const game::ProductGame product = game::build_product(*r.game, r.dfa_view);
  std::ostringstream h;
  h << "scenario: " << (r.scenario.name.empty() ? r.scenario.problem : r.scenario.name) << "\n"
    << "task: " << r.scenario.task << "\n";
  if (r.scenario.objective == synth::Objective::minmax && r.solution)
    h << "quasar min budget: "
      << (r.winning() ? std::to_string(r.solution->initial_value()) : std::string("infinity"))
      << "\n";
  return prism_model(r.arena, product, h.str());
}

}  // namespace quasar::io
