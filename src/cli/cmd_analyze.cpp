// `quasar analyze` — what if: the min budget and cooperative value per human bound K, the
// regret per budget B, the min budget per top-level conjunct of the task. All the work is
// in io::analyze (one solve per point). Sweeps beyond one machine: `--shard I/N` computes a
// share of the points, `--jobs-file F --shards N` writes one command per shard (for GNU
// parallel or a Slurm array), `--merge` joins the shards into the serial result.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <climits>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/world_options.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/limits.hpp"
#include "io/analyze.hpp"

namespace quasar::cli {
namespace {

struct AnalyzeArgs {
  WorldArgs world;
  SolverArgs solver;
  std::uint32_t max_human_bound = 10;
  std::string timeout;
  bool json = false;
  std::string shard, jobs_file, out, html;
  std::uint32_t shards = 0;
  std::vector<std::string> merge;
};

std::string dump(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

/// Writes `text` to --out (atomically) or stdout.
void emit(const AnalyzeArgs& a, const std::string& text) {
  if (a.out.empty())
    std::cout << text << std::flush;
  else
    write_file_atomic(a.out, text);
}

/// "I/N" with 0 <= I < N.
std::pair<std::uint32_t, std::uint32_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto number = [&](const std::string& s) {
    std::uint64_t v = 0;
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
      throw Error(ErrorKind::usage, "--shard '" + text + "': expected I/N, e.g. 0/4");
    for (char c : s) v = v * 10 + static_cast<std::uint64_t>(c - '0');
    return static_cast<std::uint32_t>(v);
  };
  if (slash == std::string::npos)
    throw Error(ErrorKind::usage, "--shard '" + text + "': expected I/N, e.g. 0/4");
  const std::uint32_t i = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (n == 0 || i >= n)
    throw Error(ErrorKind::usage, "--shard '" + text + "': expected I/N with 0 <= I < N");
  return {i, n};
}

/// A word as one shell word (single-quoted unless it is plainly safe).
std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=/.,:@%") == std::string::npos)
    return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The options the user gave to `analyze`, as arguments again, without the sharding ones
/// (each job adds its own --shard and --out).
std::vector<std::string> given_arguments(const CLI::App& app) {
  std::vector<std::string> args;
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0) continue;
    const std::string name = opt->get_lnames().empty() ? "" : "--" + opt->get_lnames().front();
    if (name == "--help" || name == "--jobs-file" || name == "--shards" || name == "--shard" ||
        name == "--out" || name == "--merge" || name == "--json" || name == "--html")
      continue;
    if (!opt->nonpositional()) {
      for (const auto& r : opt->results()) args.push_back(r);
    } else if (opt->get_type_size_max() == 0) {  // a flag
      for (std::size_t i = 0; i < opt->count(); ++i) args.push_back(name);
    } else {
      for (const auto& r : opt->results()) {
        args.push_back(name);
        args.push_back(r);
      }
    }
  }
  return args;
}

std::string self_path() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("quasar");
}

std::string current_dir() {
  char buf[PATH_MAX];
  return ::getcwd(buf, sizeof buf) ? std::string(buf) : std::string(".");
}

/// The name of shard I's output beside the jobs file: jobs.txt -> jobs.shard-I-of-N.json.
std::string shard_output(const std::string& jobs_file, std::uint32_t i, std::uint32_t n) {
  std::string stem = jobs_file;
  const auto slash = stem.rfind('/');
  const auto dot = stem.rfind('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) stem.resize(dot);
  return stem + ".shard-" + std::to_string(i) + "-of-" + std::to_string(n) + ".json";
}

int write_jobs(const AnalyzeArgs& a, const CLI::App& app, const io::Scenario& sc) {
  for (const char* opt : {"--html", "--out", "--json"})
    if (app.count(opt))
      throw Error(ErrorKind::usage,
                  std::string(opt) + " belongs to the --merge step, not to --jobs-file");
  if (a.shards == 0) throw Error(ErrorKind::usage, "--jobs-file needs --shards N (N >= 1)");
  std::vector<NamedPath> outs{{a.jobs_file, "--jobs-file"}};
  for (std::uint32_t i = 0; i < a.shards; ++i)
    outs.push_back({shard_output(a.jobs_file, i, a.shards), "a shard output"});
  check_run_files(outs, scenario_inputs(sc));
  const std::vector<std::string> given = given_arguments(app);
  std::ostringstream jobs;
  for (std::uint32_t i = 0; i < a.shards; ++i) {
    // Each job changes to this folder first, so relative paths mean what they meant here
    // (also for another machine that shares the file system).
    jobs << "cd " << shell_word(current_dir()) << " && " << shell_word(self_path()) << " analyze";
    for (const auto& w : given) jobs << ' ' << shell_word(w);
    jobs << " --shard " << i << '/' << a.shards << " --out "
         << shell_word(shard_output(a.jobs_file, i, a.shards)) << '\n';
  }
  write_file_atomic(a.jobs_file, jobs.str());
  std::cerr << "quasar: wrote " << a.shards << " job" << (a.shards == 1 ? "" : "s") << " to "
            << a.jobs_file << "; run them (e.g. `parallel < " << a.jobs_file
            << "`), then merge: quasar analyze --merge "
            << shard_output(a.jobs_file, 0, a.shards)
                   .substr(0, shard_output(a.jobs_file, 0, a.shards).rfind(".shard-"))
            << ".shard-*-of-" << a.shards << ".json\n";
  return 0;
}

int print_analysis(const AnalyzeArgs& a, const io::Analysis& r, const std::string& name) {
  if (!a.html.empty())
    write_file_atomic(a.html, io::analysis_html(r, name.empty() ? r.by_goal.back().goal : name));
  emit(a, a.json ? dump(io::analysis_json(r))
                 : (name.empty() ? std::string() : "scenario: " + name + "\n") +
                       io::format_analysis(r));
  return 0;
}

int run_merge(const AnalyzeArgs& a, const CLI::App& app) {
  for (const char* opt : {"--shard", "--jobs-file", "--shards"})
    if (app.count(opt))
      throw Error(ErrorKind::usage, std::string(opt) + " and --merge exclude each other");
  // The shards carry their plan; world options here would be silently ignored.
  if (!given_arguments(app).empty())
    throw Error(
        ErrorKind::usage,
        "--merge takes only shard files, --json, --out and --html (the shards hold the rest)");
  std::vector<NamedPath> ins;
  for (const auto& f : a.merge) ins.push_back({f, "--merge"});
  check_run_files({{a.out, "--out"}, {a.html, "--html"}}, ins);
  std::vector<io::AnalysisShard> shards;
  for (const auto& f : a.merge) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_text_file(f, "analysis shard"));
    } catch (const nlohmann::json::parse_error& e) {
      throw Error(ErrorKind::input, f + ": not JSON (" + std::string(e.what()) + ")");
    }
    shards.push_back(io::shard_from_json(j, f));
  }
  return print_analysis(a, io::merge_shards(shards, a.merge), "");
}

int run_analyze(const AnalyzeArgs& a, CLI::App* app) {
  if (!a.merge.empty()) return run_merge(a, *app);
  io::Scenario sc = world_scenario(a.world, *app, TaskUse::required);
  apply_solver_options(a.solver, *app, sc);
  io::AnalyzeOptions o;
  o.max_human_bound = a.max_human_bound;
  o.threads = solver_threads(a.solver);
  if (app->count("--timeout"))
    o.deadline = Deadline::after_seconds(parse_timeout(a.timeout, "--timeout"));
  if (!a.jobs_file.empty()) {
    if (app->count("--shard"))
      throw Error(ErrorKind::usage, "--jobs-file and --shard exclude each other");
    return write_jobs(a, *app, sc);
  }
  if (app->count("--shards")) throw Error(ErrorKind::usage, "--shards needs --jobs-file");
  check_run_files({{a.out, "--out"}, {a.html, "--html"}}, scenario_inputs(sc));
  if (!a.shard.empty()) {
    if (!a.html.empty())
      throw Error(ErrorKind::usage, "--html applies to a whole sweep (or --merge), not to --shard");
    const auto [i, n] = parse_shard(a.shard);
    emit(a, dump(io::shard_json(io::analyze_shard(sc, i, n, o))));
    return 0;
  }
  return print_analysis(a, io::analyze(sc, o), sc.name);
}

}  // namespace

Command register_analyze(CLI::App& root) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* app = root.add_subcommand(
      "analyze",
      "What if: min budget and cooperative value per human bound K, regret per budget B, "
      "min budget per top-level conjunct of the task (one solve per point)");
  add_world_options(app, args->world, TaskUse::required);
  add_solver_options(app, args->solver);
  app->add_option("--max-human-bound", args->max_human_bound,
                  "Largest human bound K of the sweep (default 10; it stops at the first K "
                  "with no winning strategy)");
  app->add_option("--timeout", args->timeout,
                  "Time limit in seconds for the whole sweep (or for one shard)");
  app->add_flag("--json", args->json,
                "One JSON object: by_human_bound, by_budget, by_goal (docs/formats.md)");
  app->add_option("--out", args->out,
                  "Write the result (or the shard) to this file instead of stdout (atomically)");
  app->add_option("--html", args->html,
                  "Also write the tables and a plot per sweep as a self-contained HTML page");
  app->add_option("--shard", args->shard,
                  "Compute only shard I of N (I/N, 0 <= I < N) of the sweep's points and "
                  "write it as a quasar-analysis-shard/1 JSON object, for --merge");
  app->add_option("--jobs-file", args->jobs_file,
                  "Write one shell command per shard to this file (with --shards N): run them "
                  "with GNU parallel (`parallel < FILE`) or a job array; each writes "
                  "FILE-stem.shard-I-of-N.json beside FILE");
  app->add_option("--shards", args->shards, "Number of shards for --jobs-file");
  app->add_option("--merge", args->merge,
                  "Merge these shard files (every shard of one run, once) into the result "
                  "a serial run gives (text, or --json); no world options needed");
  return Command{app, [args, app] { return run_analyze(*args, app); }};
}

}  // namespace quasar::cli
