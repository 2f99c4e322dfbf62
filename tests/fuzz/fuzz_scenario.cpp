// libFuzzer target: the scenario loader (JSON text to a Scenario, then the algorithm
// settled as the pipeline settles it). quasar::Error is a clean
// rejection; anything else (a leaked json exception, a crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const quasar::io::Scenario sc = quasar::io::parse_scenario(text, "/base", "fuzz.json");
    // The rest of the loader: the algorithm settled for each combination of command-line
    // overrides (what the pipeline does after parsing).
    for (const bool engine_changed : {false, true})
      for (const bool objective_changed : {false, true}) {
        quasar::io::Scenario settled = sc;
        quasar::io::settle_algorithm(settled, engine_changed, objective_changed);
      }
  } catch (const quasar::Error&) {
  }
  return 0;
}
