// JSON input with positions (see json_text.hpp).
#include "io/json_text.hpp"

#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"

namespace quasar::io {

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into line:column.
    int line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string msg = e.what();
    const auto pos = msg.find("parse error");
    throw Error(ErrorKind::input, SourceLoc{source, line, col},
                "malformed JSON: " + (pos == std::string::npos ? msg : msg.substr(pos)));
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range 406 for 1e400: not a parse_error, so no position.
    std::string msg = e.what();
    const auto pos = msg.find("] ");
    throw Error(ErrorKind::input, SourceLoc{source, 0, 0},
                "malformed JSON: " + (pos == std::string::npos ? msg : msg.substr(pos + 2)));
  }
}

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  // read_text_file refuses devices and FIFOs (which would never end) before reading.
  return parse_json_text(read_text_file(path, what), path);
}

}  // namespace quasar::io
