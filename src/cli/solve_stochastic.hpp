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
  std::vector<std::string> notes;         ///< option warnings, listed under --json
  std::vector<std::string> strategy_out;  ///< JSON strategy files (--strategy-out)
  bool rollout = false;                   ///< --rollout sampled
  std::uint32_t max_steps = 1000;
  bool verify = false;  ///< also re-check each written strategy file from its text
};

/// Writes the strategy files (re-checked from the written text with --verify), samples
/// the plays, prints the run (text or --json) and returns the exit code: 0, 2 when no
/// strategy finishes almost surely (expected) or the probability is 0, 3 when the sampled
/// rollout was cut at --max-steps, 1 when a check failed.
int report_stochastic_run(const io::RunResult& r, const StochasticReportArgs& args);

}  // namespace quasar::cli
