// The one check of a subcommand's files before any work: every output can be written
// (common/files.hpp check_output_writable), and no output is the same file as another
// output or as an input (check_distinct_files). Used by solve, play, view, export.
#pragma once

#include <string>
#include <vector>

#include "common/files.hpp"
#include "io/scenario.hpp"

namespace quasar::cli {

/// The scenario's input files (scenario file, domain, problem), named for messages.
std::vector<NamedPath> scenario_inputs(const io::Scenario& sc);

/// Error(io) or Error(usage) naming the option, before anything is solved or written.
/// Empty paths and "-" (stdout) are skipped.
void check_run_files(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

}  // namespace quasar::cli
