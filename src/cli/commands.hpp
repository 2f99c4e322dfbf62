// Subcommands of the `quasar` tool. Each register_* adds its subcommand to the root app
// and returns the function that runs it once parsing is done (exit code: 0 success,
// 2 "no winning strategy", 1 error). No algorithm lives in the CLI.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace quasar::cli {

using RunFn = std::function<int()>;

/// A registered subcommand: its CLI11 app and the function that runs it.
struct Command {
  CLI::App* app = nullptr;
  RunFn run;
};

// Command register_dfa(CLI::App& root);   (one declaration per subcommand, e.g.)
Command register_solve(CLI::App& root);
Command register_dfa(CLI::App& root);
Command register_game(CLI::App& root);
Command register_export(CLI::App& root);
Command register_generate(CLI::App& root);
Command register_play(CLI::App& root);
Command register_view(CLI::App& root);
Command register_analyze(CLI::App& root);

}  // namespace quasar::cli
