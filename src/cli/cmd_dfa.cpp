// `quasar dfa` — translate an LTLf formula into its minimal DFA and print it (HOA, DOT) or
// its size. All the work is in quasar::ltlf; this file only parses flags and prints.
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/resources.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/limits.hpp"
#include "dd/dd.hpp"
#include "ltlf/parser.hpp"
#include "ltlf/translate.hpp"
#include "ltlf/writers.hpp"

namespace quasar::cli {
namespace {

struct DfaArgs {
  std::string formula;
  std::string file;
  std::string backend = "native";
  std::string mona = "mona";
  std::string empty_trace = "reject";
  bool hoa = false, dot = false, dot_ltlf2dfa = false, stats = false, json = false;
  bool weak_x = false, direct = false;
  LimitArgs limits;
};

int run_dfa(const DfaArgs& a, const CLI::App& app) {
  std::string text = a.formula;
  std::string source = "<formula>";
  if (!a.file.empty()) {
    text = read_text_file(a.file, "formula file");
    source = a.file;
  }
  if (a.file.empty() && a.formula.empty())
    throw Error(ErrorKind::usage, "give a FORMULA or --file");
  if (!a.file.empty() && !a.formula.empty())
    throw Error(ErrorKind::usage, "give either a FORMULA or --file, not both");

  const Deadline deadline = apply_limits(a.limits, app);
  const auto t0 = std::chrono::steady_clock::now();
  ltlf::FormulaStore store;
  ltlf::ParseOptions po;
  po.source_name = source;
  po.weak_x = a.weak_x;
  const ltlf::Formula f = ltlf::parse(store, text, po);
  dd::Options mo;  // the DFA's guards are small: skip the default big tables
  mo.initial_nodes = std::size_t{1} << 12;
  mo.cache_entries = std::size_t{1} << 14;
  dd::Manager mgr(mo);
  ltlf::TranslateOptions opt;
  opt.backend = ltlf::parse_backend(a.backend);
  opt.empty_trace = ltlf::parse_empty_trace(a.empty_trace);
  opt.compositional = !a.direct;
  opt.mona_path = a.mona;
  opt.deadline = deadline;
  const ltlf::Dfa dfa = ltlf::translate(store, f, mgr, opt);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::string printed = store.to_string(f);
  if (a.hoa) {
    std::cout << ltlf::to_hoa(dfa, printed);
  } else if (a.dot) {
    std::cout << ltlf::to_dot(dfa, printed);
  } else if (a.dot_ltlf2dfa) {
    std::cout << ltlf::to_dot_ltlf2dfa(dfa) << "\n";
  } else if (a.json) {
    nlohmann::json j;
    j["formula"] = printed;
    j["backend"] = ltlf::backend_name(opt.backend);
    j["states"] = dfa.num_states();
    j["accepting"] = dfa.num_accepting();
    j["edges"] = dfa.num_edges();
    j["propositions"] = dfa.propositions().size();
    j["proposition_names"] = dfa.propositions();
    j["initial_accepting"] = dfa.accepting(dfa.initial());
    j["time_s"] = secs;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "formula: " << printed << "\n"
              << "backend: " << ltlf::backend_name(opt.backend) << "\n"
              << "states: " << dfa.num_states()
              << " (including any rejecting sink; MONA's dummy state excluded)\n"
              << "accepting: " << dfa.num_accepting() << "\n"
              << "edges: " << dfa.num_edges() << "\n"
              << "propositions: " << dfa.propositions().size();
    for (const auto& p : dfa.propositions()) std::cout << ' ' << p;
    std::cout << "\ntime_s: " << secs << "\n";
  }
  return 0;
}

}  // namespace

Command register_dfa(CLI::App& root) {
  auto args = std::make_shared<DfaArgs>();
  CLI::App* app = root.add_subcommand("dfa",
                                      "Translate an LTLf formula (finite non-empty traces; X "
                                      "strong, N/WX weak) into its minimal, complete DFA. "
                                      "The initial state means 'no letter read yet' (MONA's state "
                                      "1; its dummy state 0 is dropped) and never "
                                      "accepts (see --empty-trace). Default output: size "
                                      "statistics.");
  app->add_option("FORMULA", args->formula,
                  "LTLf formula in Spot/LTLf2DFA syntax, e.g. 'F(p01 & XF(p17))'");
  app->add_option("--file", args->file,
                  "read the formula from a file (e.g. a SYNTCOMP .ltlf file)");
  auto* hoa = app->add_flag("--hoa", args->hoa,
                            "print the DFA in HOA format (Spot ltlf2dfa style, state-based set 0)");
  auto* dot = app->add_flag("--dot", args->dot, "print the DFA in Graphviz DOT format");
  auto* stats =
      app->add_flag("--stats", args->stats,
                    "print states, accepting states, edges, propositions, time (default)");
  auto* dot2 = app->add_flag("--dot-ltlf2dfa", args->dot_ltlf2dfa,
                             "print the DFA as LTLf2DFA's DOT (MONA_DFA, states from 1)");
  hoa->excludes(dot)->excludes(stats)->excludes(dot2);
  dot->excludes(stats)->excludes(dot2);
  dot2->excludes(stats);
  app->add_flag(
      "--json", args->json,
      "with --stats: one JSON object {states, accepting, edges, propositions, proposition_names, "
      "time_s, ...}");
  app->add_option("--ltlf-backend", args->backend, "translator: native (default) or mona")
      ->check(CLI::IsMember({"native", "mona"}));
  app->add_option("--mona", args->mona,
                  "the MONA binary for --ltlf-backend mona (default: mona on PATH)");
  app->add_flag("--weak-x", args->weak_x,
                "read plain X as the weak next (Spot's LTLf convention; X[!] stays strong)");
  app->add_flag(
      "--direct", args->direct,
      "native: one progression over the whole formula instead of composing its Boolean structure");
  add_limit_options(app, args->limits, false);
  app->add_option("--empty-trace", args->empty_trace,
                  "reject (default): the empty trace is never accepted | accept: the initial "
                  "state accepts iff the formula holds on the empty trace, as LTLf2DFA/MONA "
                  "count it (G(a): 2 states)")
      ->check(CLI::IsMember({"accept", "reject"}));
  return Command{app, [args, app] { return run_dfa(*args, *app); }};
}

}  // namespace quasar::cli
