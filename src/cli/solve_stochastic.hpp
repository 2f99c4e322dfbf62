// `quasar solve --objective expected | probability`: the report of a stochastic run and
// its sampled plays (--simulate N).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/pipeline.hpp"

namespace quasar::cli {

struct StochasticReportArgs {
  bool json = false;
  std::uint64_t simulate = 0;  ///< plays to sample (0 = none)
  std::uint64_t seed = 0;
  std::vector<std::string> notes;  ///< option warnings, listed under --json
};

/// Prints the run (text or --json) and returns the exit code: 0, 2 when no strategy
/// finishes almost surely (expected) or the probability is 0, 1 when the check failed.
int report_stochastic_run(const io::RunResult& r, const StochasticReportArgs& args);

}  // namespace quasar::cli
