// libFuzzer target: the scenario loader (JSON text to a Scenario, then the algorithm
// settled as the pipeline settles it). quasar::Error is a clean
// rejection; anything else (a leaked json exception, a crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "common/settings.hpp"
#include "io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const quasar::io::Scenario sc = quasar::io::parse_scenario(text, "/base", "fuzz.json");
    // The rest of the loader: the scenario's algorithm settled against the solver registry
    // for every engine and objective a command line could switch it to (what the CLI does
    // after parsing).
    namespace settings = quasar::settings;
    for (const auto& engine : settings::Table<settings::Engine>::entries)
      for (const auto& objective : settings::Table<settings::Objective>::entries) {
        quasar::io::Scenario settled = sc;
        settled.engine = engine.value;
        settled.objective = objective.value;
        quasar::io::settle_algorithm(settled);
      }
  } catch (const quasar::Error&) {
  }
  return 0;
}
