// `quasar view` — one self-contained HTML page from a play file (`quasar play --record`) or
// a strategy file (`quasar solve --strategy-out`). For small strategies the page also
// shows the strategy graph, drawn by Graphviz's `dot` when it is installed.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/subprocess.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "io/explain.hpp"
#include "io/json_text.hpp"
#include "io/play_record.hpp"
#include "io/strategy_writer.hpp"
#include "io/view_check.hpp"

namespace quasar::cli {
namespace {

struct ViewArgs {
  std::string input, output;
  std::size_t max_graph = 200;
  bool no_graph = false;
  double graph_timeout = 60;
};

/// `dot` on the PATH, or empty.
std::string find_dot() {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "";
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = std::min(p.find(':', start), p.size());
    const std::filesystem::path cand = std::filesystem::path(p.substr(start, end - start)) / "dot";
    if (end > start && ::access(cand.c_str(), X_OK) == 0) return cand.string();
    start = end + 1;
  }
  return "";
}

/// Runs `dot -Tsvg` on the DOT text (on its stdin: no temporary file, so TMPDIR plays no
/// part; no shell) within the time limit; returns the <svg> element ("" and a note on
/// failure).
std::string dot_to_svg(const std::string& dot_exe, const std::string& dot, double timeout,
                       std::string& note) {
  const ProgramRun run = run_program({dot_exe, "-Tsvg"}, dot, timeout);
  if (!run.started) {
    note = "could not run Graphviz (" + dot_exe + ": " + run.error + "); no graph drawn";
    return "";
  }
  if (run.timed_out) {
    std::ostringstream t;
    t << timeout;
    note = "Graphviz did not finish within " + t.str() +
           " s (--graph-timeout) and was stopped; no graph drawn";
    return "";
  }
  const auto at = run.output.find("<svg");
  if (run.exit_code != 0 || at == std::string::npos) {
    note = "Graphviz failed on the strategy graph; no graph drawn";
    return "";
  }
  return run.output.substr(at);
}

int run_view(const ViewArgs& a) {
  if (!(a.graph_timeout > 0) || !std::isfinite(a.graph_timeout))
    throw Error(ErrorKind::usage, "--graph-timeout must be a positive number of seconds");
  check_run_files({{a.output, "--output"}}, {{a.input, "the input file"}});
  const nlohmann::json j = io::read_json_file(a.input, "file");
  std::string page;
  const io::ViewInput kind = io::check_view_input(j, a.input);
  if (kind == io::ViewInput::play) {
    page = io::play_html(j);
  } else if (kind == io::ViewInput::counter_strategy) {
    // A lost game's counter-strategy: the page replays its witness, marked.
    page = io::play_html(j["witness_play"]);
  } else {
    const std::size_t n = j["states"].size();
    std::string note, svg;
    if (a.no_graph) {
      note = "";
    } else if (n > a.max_graph) {
      note = "The strategy has " + std::to_string(n) + " states: the graph is drawn only up to " +
             std::to_string(a.max_graph) + " (--max-graph); the table lists every state.";
    } else if (const std::string dot = find_dot(); dot.empty()) {
      note = "Graphviz (dot) is not installed: no graph drawn; the table lists every state.";
    } else {
      svg = dot_to_svg(dot, io::strategy_json_dot(j), a.graph_timeout, note);
    }
    if (!note.empty()) std::cerr << "quasar view: " << note << "\n";
    page = io::strategy_html(j, svg, note);
  }
  io::write_file_atomic(a.output, page);
  std::cout << "wrote " << a.output << "\n";
  return 0;
}

}  // namespace

Command register_view(CLI::App& root) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* app = root.add_subcommand(
      "view", "Write one self-contained HTML page of a play (replay) or of a strategy (table)");
  app->add_option("file", args->input,
                  "play.json (quasar play --record), strategy.json or a lost game's "
                  "counter-strategy file (quasar solve --strategy-out)")
      ->required();
  app->add_option("-o,--output", args->output, "The HTML file to write")->required();
  app->add_option("--max-graph", args->max_graph,
                  "Draw the strategy graph (Graphviz) up to this many states (default 200)");
  app->add_flag("--no-graph", args->no_graph, "Do not draw the strategy graph");
  app->add_option("--graph-timeout", args->graph_timeout,
                  "Stop Graphviz after this many seconds and write the page without the graph "
                  "(default 60)");
  return Command{app, [args] { return run_view(*args); }};
}

}  // namespace quasar::cli
