// quasar — command-line entry point: parses the subcommand, runs it, and turns
// quasar::Error into a message on stderr and a non-zero exit code.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/files.hpp"

namespace {

/// How errors are reported: under --json also on stdout; and the --memory-limit given, as
/// written: a failed allocation is "memory limit reached" under it and "out of memory"
/// without it; a state count or a budget over its limit is "size limit reached".
struct Mode {
  bool json = false;
  std::optional<std::string> memory_limit;
};

/// A failed allocation (std::bad_alloc, or the DD store's own message for one), as opposed
/// to a count over its limit.
bool allocation_failed(std::string_view what) {
  return what.starts_with("an allocation failed");
}

std::string kind_name(quasar::ErrorKind k, const Mode& mode, std::string_view what) {
  switch (k) {
    case quasar::ErrorKind::input:
      return "input error";
    case quasar::ErrorKind::usage:
      return "usage error";
    case quasar::ErrorKind::node_limit:
      return "node limit reached";
    case quasar::ErrorKind::time_limit:
      return "time limit reached";
    case quasar::ErrorKind::memory_limit:
      if (!allocation_failed(what)) return "size limit reached";
      if (!mode.memory_limit) return "out of memory";
      return "memory limit reached (--memory-limit " + *mode.memory_limit + " MiB)";
    case quasar::ErrorKind::io:
      return "i/o error";
    case quasar::ErrorKind::internal:
      return "internal error";
  }
  return "error";
}

/// Reports an error: a line on stderr, and under --json also
/// {"error": {"kind", "message", "file", "line", "column"}} on stdout.
/// kind: the machine-readable name (input, usage, node_limit, time_limit, memory_limit, io,
/// internal); the stderr line uses the readable one.
int report(Mode mode, quasar::ErrorKind kind, const std::string& what, const std::string& message,
           const std::optional<quasar::SourceLoc>& loc) {
  // "time limit reached during ..." already says what kind it is: do not say it twice.
  const std::string head = kind_name(kind, mode, what);
  if (std::string_view(what).starts_with(head))
    std::cerr << "quasar: " << what << '\n';
  else
    std::cerr << "quasar: " << head << ": " << what << '\n';
  if (mode.json) {
    static const char* const keys[] = {"input",        "usage", "node_limit", "time_limit",
                                       "memory_limit", "io",    "internal"};
    nlohmann::json e{{"kind", keys[static_cast<int>(kind)]},
                     {"message", message},
                     {"file", nullptr},
                     {"line", nullptr},
                     {"column", nullptr}};
    if (loc) {
      if (!loc->file.empty()) e["file"] = loc->file;
      if (loc->line > 0) e["line"] = loc->line;
      if (loc->column > 0) e["column"] = loc->column;
    }
    // Names from the input may hold invalid UTF-8: replace it rather than throw.
    std::cout << nlohmann::json{{"error", e}}.dump(-1, ' ', false,
                                                   nlohmann::json::error_handler_t::replace)
              << std::endl;
  }
  return 1;
}

/// The exit codes of one subcommand, for the end of its --help.
std::string exit_codes(const std::string& subcommand) {
  if (subcommand == "solve")
    return "Exit codes: 0 success (a winning strategy exists), 2 no winning strategy, 3 a "
           "printed play did not finish (within --max-steps, or it cycles), 1 error.";
  if (subcommand == "play")
    return "Exit codes: 0 the play ended (task completed, quit, or --max-steps), 2 no winning "
           "strategy (nothing to play), 1 error.";
  return "Exit codes: 0 success, 1 error.";
}

}  // namespace

int main(int argc, char** argv) {
  // A run killed while writing an output leaves no temporary file (common/files.hpp).
  quasar::temp_files::install_signal_cleanup();
  CLI::App app{"quasar — symbolic quantitative reactive synthesis for human-robot manipulation"};
  app.set_version_flag("--version", std::string("quasar ") + QUASAR_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 error; solve and play also 2 (no winning strategy), "
      "solve 3 (a printed play did not finish): see each subcommand's --help.");

  std::vector<quasar::cli::Command> commands;
  // Subcommands register here (one line each): commands.push_back(quasar::cli::register_x(app));
  commands.push_back(quasar::cli::register_solve(app));
  commands.push_back(quasar::cli::register_dfa(app));
  commands.push_back(quasar::cli::register_game(app));
  commands.push_back(quasar::cli::register_export(app));
  commands.push_back(quasar::cli::register_generate(app));
  commands.push_back(quasar::cli::register_play(app));
  commands.push_back(quasar::cli::register_view(app));
  commands.push_back(quasar::cli::register_analyze(app));
  // Each subcommand's help ends with its own exit codes (CLI11 would repeat the root's).
  for (auto& cmd : commands) cmd.app->footer(exit_codes(cmd.app->get_name()));

  // Decided before parsing so that option errors are reported as JSON too.
  Mode mode;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg == "--json") mode.json = true;
    if (arg == "--memory-limit" && i + 1 < argc) mode.memory_limit = argv[i + 1];
    if (arg.starts_with("--memory-limit=")) mode.memory_limit = std::string(arg.substr(15));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (mode.json) return report(mode, quasar::ErrorKind::usage, e.what(), e.what(), std::nullopt);
    app.exit(e);
    return 1;
  }
  try {
    for (auto& cmd : commands)
      if (cmd.app->parsed()) return cmd.run();
  } catch (const quasar::Error& e) {
    return report(mode, e.kind(), e.what(), e.message(), e.location());
  } catch (const std::bad_alloc&) {
    const char* what = "an allocation failed";
    return report(mode, quasar::ErrorKind::memory_limit, what, what, std::nullopt);
  } catch (const std::exception& e) {
    return report(mode, quasar::ErrorKind::internal, e.what(), e.what(), std::nullopt);
  }
  return 1;
}
