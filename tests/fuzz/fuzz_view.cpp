// libFuzzer target: the readers of `quasar view` — JSON text to the check of a play,
// strategy, regret-strategy or counter-strategy file (src/io/view_check.cpp), then the page
// (and for strategies the DOT text) of every file the check accepts. quasar::Error is a
// clean rejection; anything else (a json exception the checks let through, a crash, a
// sanitizer report) is a bug. The page must also embed the file exactly: the data element
// parses back to the file (no "</script>" inside it).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "common/error.hpp"
#include "io/json_text.hpp"
#include "io/play_record.hpp"
#include "io/view_check.hpp"

namespace {

void check_embedded(const std::string& page, const char* id, const nlohmann::json& j) {
  const std::size_t at = page.find(std::string("id=\"") + id + "\">");
  if (at == std::string::npos) std::abort();
  const std::size_t open = page.find('>', at) + 1;
  const std::size_t close = page.find("</script>", open);
  if (close == std::string::npos) std::abort();
  if (nlohmann::json::parse(page.substr(open, close - open)) != j) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json j = quasar::io::parse_json_text(text, "fuzz.json");
    switch (quasar::io::check_view_input(j, "fuzz.json")) {
      case quasar::io::ViewInput::play:
        check_embedded(quasar::io::play_html(j), "play-data", j);
        break;
      case quasar::io::ViewInput::counter_strategy:
        check_embedded(quasar::io::play_html(j["witness_play"]), "play-data", j["witness_play"]);
        break;
      case quasar::io::ViewInput::strategy: {
        const std::string dot = quasar::io::strategy_json_dot(j);
        (void)dot;
        check_embedded(quasar::io::strategy_html(j, "<svg><a href=\"x\">s</a></svg>", "note"),
                       "strategy-data", j);
        break;
      }
    }
  } catch (const quasar::Error&) {
  }
  return 0;
}
