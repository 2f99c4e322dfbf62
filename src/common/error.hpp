// quasar::Error — the one exception type library code throws. The CLI turns it into a
// message on stderr and an exit code; library code never prints or exits.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace quasar {

/// A position in an input file (1-based line and column; 0 = unknown).
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

enum class ErrorKind {
  input,         ///< malformed or inconsistent input (file, formula, scenario)
  usage,         ///< misuse of an API or of a command-line option
  node_limit,    ///< the decision-diagram node limit was reached
  time_limit,    ///< the deadline passed
  memory_limit,  ///< an allocation failed or a memory budget was exceeded
  io,            ///< a file could not be read or written
  internal,      ///< a broken invariant: a bug in quasar
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind), message_(message) {}
  Error(ErrorKind kind, SourceLoc loc, const std::string& message)
      : std::runtime_error(format(loc, message)),
        kind_(kind),
        loc_(std::move(loc)),
        message_(message) {}

  ErrorKind kind() const noexcept { return kind_; }
  /// The position the error refers to, if any.
  const std::optional<SourceLoc>& location() const noexcept { return loc_; }
  /// The message without the "file:line:column: " prefix that what() carries.
  const std::string& message() const noexcept { return message_; }

 private:
  static std::string format(const SourceLoc& loc, const std::string& message) {
    std::string out = loc.file.empty() ? std::string("<input>") : loc.file;
    if (loc.line > 0) {
      out += ':' + std::to_string(loc.line);
      if (loc.column > 0) out += ':' + std::to_string(loc.column);
    }
    return out + ": " + message;
  }

  ErrorKind kind_;
  std::optional<SourceLoc> loc_;
  std::string message_;
};

}  // namespace quasar
