// check_run_files (see output_files.hpp).
#include "cli/output_files.hpp"

namespace quasar::cli {

std::vector<NamedPath> scenario_inputs(const io::Scenario& sc) {
  return {{sc.source, "the scenario file"},
          {sc.domain, "the domain file"},
          {sc.problem, "the problem file"}};
}

void check_run_files(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  for (const auto& [path, option] : outputs)
    if (!path.empty() && path != "-") check_output_writable(path, option);
  check_distinct_files(outputs, inputs);
}

}  // namespace quasar::cli
