// `quasar solve` — solve a scenario (file and/or flags; flags override the file) and print
// the value, sizes, times; optionally verify, write the strategy, print a rollout.
// Exit: 0 winning strategy, 2 none, 1 error. All the work is in io::run_pipeline.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/progress.hpp"
#include "cli/resources.hpp"
#include "cli/solve_game.hpp"
#include "cli/solve_outputs.hpp"
#include "cli/solve_stochastic.hpp"
#include "cli/world_options.hpp"
#include "common/checked.hpp"
#include "common/error.hpp"
#include "io/explain.hpp"
#include "io/game_file.hpp"
#include "io/pipeline.hpp"
#include "io/play_record.hpp"
#include "io/report.hpp"
#include "io/solver_table.hpp"
#include "io/strategy_writer.hpp"
#include "pddl/pddl.hpp"
#include "play/play.hpp"
#include "play/rollout.hpp"
#include "synth/regret.hpp"

namespace quasar::cli {
namespace {

struct SolveArgs {
  WorldArgs world;
  SolverArgs solver;
  OutputArgs out;
  std::string rollout, html;
  double epsilon = 0.1;
  std::uint64_t simulate = 0;
  std::uint64_t seed = 0;
  bool json = false, verify = false, all_optimal = false, explain = false, list_engines = false;
  LimitArgs limits;
  std::uint32_t max_steps = 1000;
  std::int64_t budget = 0;
  std::string reg_factor;
  std::string ranking = "plain";
  bool count_graphs = false;
  bool utility_zero_code = false;
  bool stats = false;  ///< the engine's counters on a "stats:" line (always in --json)
  std::string symmetry = "off";
};

std::string counts_text(const std::optional<synth::RegretGraphCounts>& c, const char* leaf_name) {
  if (!c) return "not computed (--count-graphs)";
  std::ostringstream os;
  os << c->states << " states, " << c->leaves << " leaves, ";
  if (c->edges) os << *c->edges << " edges, ";
  os << leaf_name << " {";
  for (std::size_t i = 0; i < c->leaf_values.size(); ++i) os << (i ? "," : "") << c->leaf_values[i];
  os << "}";
  if (c->fp_layer) os << ", fp layer " << *c->fp_layer;
  return os.str();
}

/// The replay page of a rollout (the --rollout policy, adversarial by default), if --html;
/// in a lost game, of the explanation's witness.
std::string replay_html(const SolveArgs& a, const io::RunResult& r,
                        const std::optional<play::HumanPolicy>& policy,
                        const LostGame* lost = nullptr) {
  if (a.html.empty()) return "";
  if (lost) return io::play_html(io::witness_play_json(r, lost->explanation));
  if (!r.playable()) return "";
  return io::play_html(
      io::autoplay_json(r, policy.value_or(play::HumanPolicy::adversarial), a.seed, a.max_steps));
}

/// Output of `solve --objective regret` (the pipeline has run).
int report_regret(const SolveArgs& a, const io::Scenario& sc, io::RunResult& r,
                  const PlayRequest& q, const Deadline& deadline,
                  const std::vector<std::string>& notes) {
  const synth::RegretSolution& sol = *r.regret;
  const synth::RegretReport& rep = sol.report();
  const bool win = rep.min_budget != dd::kInf;
  std::optional<io::Explanation> why;  // a lost game: why there is no budget
  if (!win) {
    io::ExplainOptions eo;
    eo.conjuncts = false;
    eo.deadline = deadline;
    why = io::explain_lost_game(r, eo);
  }
  WrittenOutputs written;
  if (win) written = write_strategies(a.out, r, nullptr, deadline);
  const PlayResults plays = win ? run_plays(q, r) : PlayResults{};
  const std::string html_text = replay_html(a, r, q.rollout);
  deadline.check("output");
  if (!html_text.empty()) io::write_file_atomic(a.html, html_text);
  const auto& check = r.regret_check;
  if (a.json) {
    nlohmann::json j = io::result_json(r);
    for (const auto& n : notes) j["warnings"].push_back(n);
    put_plays(j, plays, q, r);
    if (why) j["explanation"] = io::explanation_json(r, *why);
    j["memory_mb"] = peak_memory_mb();
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
  } else {
    std::ostringstream os;
    if (!sc.name.empty()) os << "scenario:    " << sc.name << "\n";
    os << "objective:   regret, engine " << io::to_string(r.scenario.engine);
    if (r.scenario.engine == synth::Engine::symbolic) os << " (" << io::to_string(sc.tr) << ")";
    os << ", algorithm " << io::to_string(r.solver->algorithm) << "\n";
    if (!win) {
      os << "value:       no winning min-max strategy: the human can always prevent the task, "
            "so no budget exists and regret is undefined\n";
    } else {
      os << "regret:      " << rep.regret << " (worst case over every human behaviour, never "
         << "exceeding the budget)\n";
      os << "budget:      " << rep.budget << " (min budget " << rep.min_budget
         << "; cooperative optimum " << value_text(rep.coop_value) << ")\n";
      os << "G^u:         " << counts_text(rep.graph_of_utility, "leaf utilities") << "\n";
      os << "G^br:        " << counts_text(rep.graph_of_best_response, "leaf regrets") << "\n";
      auto it = [](const std::optional<std::uint32_t>& v) {
        return v ? std::to_string(*v) : std::string("-");
      };
      os << "iterations:  minmax " << it(rep.iterations.minmax) << ", coop "
         << it(rep.iterations.coop) << ", regret " << it(rep.iterations.regret) << "\n";
    }
    os << "game:        " << r.game->graph.num_states() << " states, "
       << game::reference_edges(r.game->graph, r.arena.turns)
       << " edges (DFA: " << r.dfa.num_states() << " states)\n";
    os << time_line(r);
    if (check) os << verified_line(check->ok, check->message);
    for (const auto& f : written.written) os << "strategy:    written to " << f << "\n";
    if (!html_text.empty()) os << "replay page: written to " << a.html << "\n";
    if (q.rollout && !win) os << "rollout:     none (no winning strategy)\n";
    os << plays_text(plays, q, r);
    if (why) os << "\nwhy:\n" << io::format_explanation(r, *why);
    std::cout << os.str();
  }
  if (!win)
    std::cerr << "quasar: no winning min-max strategy: the task cannot be guaranteed, so regret "
                 "synthesis has no budget\n";
  for (const auto& f : written.failed) std::cerr << "quasar: " << f << "\n";
  // A cut-off play exits 3, as for min-max (docs/cli.md).
  const bool unfinished = report_unfinished(plays, q, sc.objective);
  if (check && !check->ok) {
    std::cerr << "quasar: internal error: regret strategy verification failed: " << check->message
              << "\n";
    return 1;
  }
  if (!written.failed.empty()) return 1;
  if (unfinished) return 3;
  return win ? 0 : 2;
}

/// The regret-only flags: an error where they would change nothing the user asked for, a
/// warning (in `notes`) where they are merely redundant.
void check_regret_flags(const SolveArgs& a, const CLI::App& app, const io::Scenario& sc,
                        std::vector<std::string>& notes) {
  const bool regret = sc.objective == synth::Objective::regret;
  const io::Algorithm algorithm = io::resolved_algorithm(sc);
  if (app.count("--count-graphs") > 0) {
    if (!regret && !settings::is_admissible(sc.objective))
      throw Error(ErrorKind::usage,
                  "--count-graphs counts the regret graphs (--objective regret) or the "
                  "budget-unrolled graph (admissible objectives)");
    if (regret && algorithm != io::Algorithm::fast)
      notes.push_back("--count-graphs is redundant with --algorithm " +
                      std::string(io::to_string(algorithm)) + " (it always counts G^u / G^br)");
  }
  if (app.count("--utility-zero-code") > 0 &&
      !(regret && sc.engine == synth::Engine::symbolic && algorithm == io::Algorithm::vi))
    throw Error(ErrorKind::usage,
                "--utility-zero-code applies to --objective regret --engine symbolic only "
                "(it reproduces the symbolic engine's iteration count)");
  if (app.count("--reg-factor") > 0 && a.reg_factor.empty())
    throw Error(ErrorKind::usage, "--reg-factor: empty value (give a decimal >= 1, e.g. 1.25)");
}

/// The scenario of a world run: the file and flags, the budget flags, and the checks of the
/// options that cannot apply (errors, or warnings added to `notes`).
io::Scenario solve_scenario(const SolveArgs& a, CLI::App* app,
                            std::optional<play::HumanPolicy>& policy,
                            std::vector<std::string>& notes) {
  auto given = [&](const char* name) { return app->count(name) > 0; };
  io::Scenario sc = world_scenario(a.world, *app, TaskUse::required);
  apply_solver_options(a.solver, *app, sc);
  apply_budget_options(a.budget, a.reg_factor, *app, sc);
  const bool stochastic = settings::is_stochastic(sc.objective);
  // The stochastic objectives' rollout samples the human from the model (solve_stochastic).
  if (!a.rollout.empty() && a.rollout == "sampled" && !stochastic)
    throw Error(ErrorKind::usage,
                "--rollout sampled draws the stochastic human (--objective expected or "
                "probability)");
  if (!a.rollout.empty() && !(stochastic && a.rollout == "sampled"))
    policy = play::parse_policy(a.rollout);
  // Options that cannot apply are errors when the user expects them to change the result,
  // warnings when they only shape output that this run does not print.
  if (given("--node-limit") && sc.engine != synth::Engine::symbolic)
    throw Error(ErrorKind::usage,
                "--node-limit bounds decision diagrams: it applies to --engine symbolic only");
  if (given("--all-optimal") && !a.verify)
    throw Error(ErrorKind::usage, "--all-optimal is a --verify setting (add --verify)");
  if (stochastic && (policy || !a.html.empty() || a.explain))
    throw Error(ErrorKind::usage,
                "--rollout " + (a.rollout.empty() ? std::string("POLICY") : a.rollout) +
                    ", --html and --explain are not available for --objective " +
                    std::string(io::to_string(sc.objective)) +
                    " yet (--rollout sampled: one play against the stochastic human; "
                    "--simulate N)");
  if (stochastic && std::any_of(a.out.strategy_out.begin(), a.out.strategy_out.end(),
                                [](const std::string& p) { return p.ends_with(".dot"); }))
    throw Error(ErrorKind::usage,
                "--strategy-out: the stochastic objectives write JSON strategy files only");
  const bool sampled = a.simulate > 0 || (stochastic && a.rollout == "sampled") ||
                       (policy && (*policy == play::HumanPolicy::random ||
                                   *policy == play::HumanPolicy::epsilon_greedy));
  if (given("--seed") && !sampled)
    notes.push_back(
        "--seed is ignored (it seeds --rollout random / epsilon-greedy and --simulate)");
  if (given("--epsilon") && a.simulate == 0 &&
      !(policy && *policy == play::HumanPolicy::epsilon_greedy))
    notes.push_back("--epsilon is ignored without --rollout epsilon-greedy or --simulate");
  if (given("--max-steps") && !policy && a.simulate == 0 && a.rollout != "sampled")
    notes.push_back("--max-steps is ignored without --rollout or --simulate");
  if (given("--dot-max-states") &&
      std::none_of(a.out.strategy_out.begin(), a.out.strategy_out.end(),
                   [](const std::string& p) { return p.size() > 4 && p.ends_with(".dot"); }))
    notes.push_back("--dot-max-states is ignored without a .dot --strategy-out");
  check_regret_flags(a, *app, sc, notes);
  print_warnings(notes);
  check_outputs(a.out);
  {
    std::vector<NamedPath> outs{{a.html, "--html"}};
    for (const auto& p : a.out.strategy_out) outs.emplace_back(p, "--strategy-out");
    check_run_files(outs, scenario_inputs(sc));
  }
  if (a.explain && sc.objective != synth::Objective::minmax)
    throw Error(ErrorKind::usage, "--explain explains min-max values (--objective minmax)");
  return sc;
}

/// What a min-max / coop / qual run did, as more outputs than the result itself.
struct MinmaxOutputs {
  const PlayRequest& q;
  const PlayResults& plays;
  const std::optional<LostGame>& lost;
  const std::optional<play::WorstCase>& worst;
  const WrittenOutputs& written;
  const std::string& html_text;
};

/// The --json object of a min-max / coop / qual run.
nlohmann::json minmax_json(const io::RunResult& run, const std::vector<std::string>& notes,
                           const MinmaxOutputs& o) {
  const io::RunResult* r = &run;
  const auto& [q, plays, lost, worst, written, html_text] = o;
  (void)html_text;
  nlohmann::json j = io::result_json(*r);
  for (const auto& n : notes) j["warnings"].push_back(n);
  put_plays(j, plays, q, *r);
  if (lost) {
    j["counter_play"] = counter_play_json(*r, lost->play);
    j["explanation"] = io::explanation_json(*r, lost->explanation);
  }
  if (worst) {
    nlohmann::json iv = nlohmann::json::array();
    for (const auto& x : worst->interventions)
      iv.push_back(
          {{"step", x.step + 1},
           {"human", play::format_op(r->arena, x.human_op)},
           {"value_after", x.value_after},
           {"value_if_pass", x.value_if_pass == dd::kInf ? nlohmann::json(nullptr)
                                                         : nlohmann::json(x.value_if_pass)}});
    j["explain"] = {
        {"worst_case_cost", worst->play.steps.empty() ? 0 : worst->play.steps.back().cost_so_far},
        {"steps", worst->play.steps.size()},
        {"interventions", iv}};
  }
  nlohmann::json consts = nlohmann::json::object();
  for (const auto& [name, v] : r->constant_props) consts[name] = v;
  if (!r->constant_props.empty()) j["constant_atoms"] = consts;
  j["strategy_files"] = written.written;
  j["errors"] = written.failed;
  j["memory_mb"] = peak_memory_mb();
  return j;
}

/// "symmetry:   ..." (the game and product lines above are the quotient's).
std::string symmetry_text(const io::SymmetryInfo& s) {
  std::ostringstream os;
  os << "symmetry:    ";
  if (!s.symmetry) return os.str() + "no interchangeable objects\n";
  for (std::size_t i = 0; i < s.orbits.size(); ++i) {
    os << (i ? ", " : "") << "{";
    for (std::size_t k = 0; k < s.orbits[i].size(); ++k) os << (k ? " " : "") << s.orbits[i][k];
    os << "}";
  }
  os << "; " << s.states_after << " game states solved";
  if (s.states_before) os << " for " << *s.states_before << " real ones";
  return os.str() + "\n";
}

/// The text report of a min-max / coop / qual run.
std::string minmax_text(const SolveArgs& a, const io::Scenario& sc, const io::RunResult& run,
                        const std::optional<play::HumanPolicy>& policy, const MinmaxOutputs& o) {
  const io::RunResult* r = &run;
  const auto& [q, plays, lost, worst, written, html_text] = o;
  const synth::Solution& sol = *r->solution;
  const bool win = r->winning();
  const auto stats = sol.stats();
  const io::RunSizes sizes = io::run_sizes(*r);
  const std::uint64_t game_states = sizes.game_states, prod_states = sizes.product_states;
  const bool have_game = sizes.game_edges.has_value(), have_prod = sizes.product_edges.has_value();
  const std::uint64_t game_edges = sizes.game_edges.value_or(0);
  const std::uint64_t prod_edges = sizes.product_edges.value_or(0);
  std::ostringstream os;
  if (!sc.name.empty()) os << "scenario:    " << sc.name << "\n";
  os << "objective:   " << io::to_string(sc.objective) << ", engine "
     << io::to_string(r->scenario.engine);
  if (r->scenario.engine == synth::Engine::symbolic) os << " (" << io::to_string(sc.tr) << ")";
  os << ", algorithm " << io::to_string(r->solver->algorithm) << "\n";
  if (win) {
    const char* what = sc.objective == synth::Objective::minmax ? " (min budget)"
                       : sc.objective == synth::Objective::coop ? " (cooperative value)"
                                                                : " (winning)";
    os << "value:       " << sol.initial_value() << what << "\n";
  } else {
    os << "value:       no winning strategy: "
       << (r->arena.human_ops.empty()
               ? "no play reaches the task (the human has no action here, so the world "
                 "itself prevents it)\n"
               : "the human can always prevent the task\n");
  }
  for (const auto& [name, v] : r->constant_props)
    os << "note:        the atom '" << name << "' can never "
       << (v ? "be false (a static fact of the problem)" : "hold (no reachable state has it)")
       << "; it is read as " << (v ? "true" : "false") << "\n";
  if (!r->solver->iterations)
    os << "iterations:  - (" << io::to_string(r->solver->algorithm) << ")\n";
  else
    os << "iterations:  " << sol.iterations() << "\n";
  os << "game:        " << game_states << " states";
  if (have_game) os << ", " << game_edges << " edges";
  os << "\nproduct:     " << prod_states << " states";
  if (have_prod) os << ", " << prod_edges << " edges";
  os << " (DFA: " << r->dfa.num_states() << " states)\n";
  if (r->symmetry) os << symmetry_text(*r->symmetry);
  os << "bool vars:   " << r->bool_vars << "\n";
  os << time_line(*r);
  if (a.stats && !stats.empty()) {
    os << "stats:       ";
    bool first = true;
    for (const auto& [k, v] : stats) {
      os << (first ? "" : ", ") << k << " " << v;
      first = false;
    }
    os << "\n";
  }
  if (r->check) os << verified_line(r->check->ok, r->check->message);
  for (const auto& p : written.written)
    os << (lost ? "counter-strategy: written to " : "strategy:    written to ") << p << "\n";
  if (!html_text.empty()) os << "replay page: written to " << a.html << "\n";
  if (lost)
    os << "\nwhy: the human has a counter to every robot action.\n"
       << io::format_explanation(*r, lost->explanation);
  if (policy && !win) os << "rollout:     none (no winning strategy)\n";
  os << plays_text(plays, q, *r);
  if (worst) {
    // With --rollout adversarial the worst case is the play just printed: not twice.
    const std::string worst_text = play::format_rollout(r->arena, *r->game, worst->play);
    const bool same =
        plays.rollout && play::format_rollout(r->arena, *r->game, *plays.rollout) == worst_text;
    os << "\nworst case (the adversarial human):"
       << (same ? std::string(" the rollout above\n") : "\n" + worst_text)
       << "interventions that raise its cost:\n"
       << play::format_interventions(r->arena, *worst);
  }
  return os.str();
}

/// Output of a min-max / coop / qual run (the pipeline has run): plays, explanation of a
/// lost game, strategy files, the page, the report; the exit code.
int report_minmax(const SolveArgs& a, const io::Scenario& sc, io::RunResult& run,
                  const PlayRequest& q, const Deadline& deadline,
                  const std::vector<std::string>& notes) {
  io::RunResult* r = &run;
  const std::optional<play::HumanPolicy>& policy = q.rollout;
  const synth::Solution& sol = *r->solution;
  const bool win = r->winning();

  // A lost game is explained by the human's counter-strategy and a witness play.
  std::optional<LostGame> lost;
  if (!win) lost = explain_lost(*r, deadline, a.explain);
  const PlayResults plays = win ? run_plays(q, *r) : PlayResults{};
  const std::string html_text = replay_html(a, *r, policy, lost ? &*lost : nullptr);
  deadline.check("output");
  // Strategy files (each written atomically; one that cannot be produced spares the rest).
  const WrittenOutputs written = write_strategies(a.out, *r, lost ? &*lost : nullptr, deadline);
  if (!html_text.empty()) io::write_file_atomic(a.html, html_text);
  std::optional<play::WorstCase> worst;
  if (a.explain && win) worst = play::explain_worst_case(*r->game, r->dfa_view, sol, a.max_steps);

  const MinmaxOutputs o{q, plays, lost, worst, written, html_text};
  if (a.json)
    std::cout
        << minmax_json(*r, notes, o).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
        << std::endl;
  else
    std::cout << minmax_text(a, sc, *r, policy, o);
  for (const auto& f : written.failed) std::cerr << "quasar: " << f << "\n";
  const bool unfinished = report_unfinished(plays, q, sc.objective);
  if (r->check && !r->check->ok) {
    std::cerr << "quasar: internal error: strategy verification failed: " << r->check->message
              << "\n";
    return 1;
  }
  if (!written.failed.empty()) return 1;
  if (unfinished) return 3;
  return win ? 0 : 2;
}

int run_solve(const SolveArgs& a, CLI::App* app) {
  auto given = [&](const char* name) { return app->count(name) > 0; };
  if (a.list_engines) {
    if (a.json)
      std::cout << io::solver_table_json().dump(1) << std::endl;
    else
      std::cout << io::solver_table_text();
    return 0;
  }
  const bool refined = a.ranking == "refined";
  if (!refined && a.ranking != "plain")
    throw Error(ErrorKind::usage, "--ranking: expected plain or refined, got '" + a.ranking + "'");
  if (refined && (given("--budget") || given("--reg-factor")))
    throw Error(ErrorKind::usage, "--ranking refined has no budget: drop --budget / --reg-factor");
  if (!a.world.scenario_file.empty() && io::is_game_file(a.world.scenario_file)) {
    synth::check_budget_or_factor(given("--budget"), given("--reg-factor"), "--budget",
                                  "--reg-factor");
    if (refined && a.solver.objective != "admissible")
      throw Error(ErrorKind::usage, "--ranking refined needs --objective admissible");
    GameSolveArgs g{a.solver.objective,          std::nullopt, a.reg_factor, a.json, a.verify,
                    apply_limits(a.limits, *app)};
    g.refined = refined;
    if (given("--budget")) g.budget = a.budget;
    return solve_game_file(a.world.scenario_file, g, *app);
  }
  std::optional<play::HumanPolicy> policy;
  std::vector<std::string> notes;  // option warnings: printed now, listed under --json
  const io::Scenario sc = solve_scenario(a, app, policy, notes);
  const PlayRequest q{policy, a.seed, a.max_steps, a.epsilon, a.simulate};
  if (refined && sc.objective != synth::Objective::admissible)
    throw Error(ErrorKind::usage, "--ranking refined needs --objective admissible");

  io::RunOptions ro;
  ro.deadline = apply_limits(a.limits, *app);
  ro.node_limit = a.limits.node_limit;
  ro.verify = a.verify;
  ro.threads = solver_threads(a.solver);
  ro.all_optimal = a.all_optimal;
  ro.need_explicit_game = policy.has_value() || a.simulate > 0 || !a.out.strategy_out.empty() ||
                          a.explain || !a.html.empty();
  ro.count_graphs = a.count_graphs;
  if (refined) ro.admissible_ranking = synth::AdmissibleRanking::refined;
  ro.utility_zero_code = a.utility_zero_code;
  ro.symmetry = game::parse_symmetry_mode(a.symmetry);
  StderrProgress progress;
  ro.progress = &progress;
  std::unique_ptr<io::RunResult> r = io::run_pipeline(sc, ro);
  print_warnings(io::world_warnings(r->arena));
  print_warnings(r->notes);  // what resolving the settings changed
  print_engine_choice(*r);
  if (r->regret) return report_regret(a, sc, *r, q, ro.deadline, notes);
  if (r->admissible)
    return report_admissible_run(*r, {a.json, a.verify, a.out, q, a.html}, ro.deadline);
  if (r->expected || r->budget_probability)
    return report_stochastic_run(*r, {a.json, a.simulate, a.seed, notes, a.out.strategy_out,
                                      a.rollout == "sampled", a.max_steps, a.verify});
  return report_minmax(a, sc, *r, q, ro.deadline, notes);
}

}  // namespace

Command register_solve(CLI::App& root) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* app = root.add_subcommand(
      "solve", "Synthesize a strategy for a scenario (min-max, cooperative, qualitative, regret)");
  add_world_options(app, args->world, TaskUse::required);
  add_solver_options(app, args->solver);
  add_output_options(app, args->out);
  app->add_option("--rollout", args->rollout,
                  "Print a play: adversarial | cooperative | pass | random | epsilon-greedy "
                  "(regret: per step the utility so far, the best alternative and the regret "
                  "value); --objective expected / probability: sampled (the human drawn from "
                  "the model, --seed; per step the move's probability and the exact value). A play "
                  "that does not finish within --max-steps exits 3 (every "
                  "objective); cooperative (coop) strategies finish only with a helping human");
  app->add_option("--simulate", args->simulate,
                  "Play N rollouts against each human type (adversarial, cooperative, random, "
                  "epsilon-greedy): success rate and mean cost with 95% confidence half-widths; "
                  "--objective expected / probability: N plays against the stochastic human")
      ->check(integer_range(1, 100000000));
  app->add_option("--epsilon", args->epsilon,
                  "epsilon-greedy human: cooperative, but a uniformly random response with "
                  "probability EPSILON in [0, 1] (default 0.1)")
      ->check(CLI::Range(0.0, 1.0));
  app->add_option("--html", args->html,
                  "Write the replay page (HTML) of a rollout (--rollout policy, default "
                  "adversarial); in a lost game, of the explanation's witness");
  app->add_option("--seed", args->seed,
                  "Seed for --rollout random / epsilon-greedy (--simulate: play i uses seed + i)")
      ->check(integer_range(0, UINT64_MAX));
  app->add_option("--max-steps", args->max_steps,
                  "Rollout length limit (default 1000; --simulate too)")
      ->check(integer_range(0, UINT32_MAX));
  app->add_flag("--json", args->json, "One JSON object on stdout");
  app->add_flag("--list-engines", args->list_engines,
                "Print the solver table (every engine, algorithm and store with the objectives "
                "it solves, its defaults and what its iterations count) and exit; with --json "
                "as JSON (format quasar-engines/1)");
  app->add_flag("--explain", args->explain,
                "Min-max: print the worst-case play and the human moves that raise its cost. A "
                "lost game is always explained (witness, dead step, moves that matter, largest "
                "winnable human bound); --explain also re-solves it without each top-level "
                "conjunct of the task");
  app->add_flag("--verify", args->verify, "Check the strategy with the independent checker");
  app->add_option("--symmetry", args->symmetry,
                  "off (default) | on | auto: solve the quotient under interchangeable objects "
                  "(same types, costs and role, not named by the task) on the explicit engine's "
                  "minmax / coop / qual; the game and product sizes are then the quotient's. on "
                  "warns where it does not apply");
  app->add_flag("--stats", args->stats,
                "Print the engine's internal counters (a \"stats:\" line; --json always has them)");
  app->add_flag("--all-optimal", args->all_optimal,
                "Verify every optimal action, not only the chosen one");
  app->add_option("--budget", args->budget,
                  "Regret: the budget B every play must stay within (>= the min budget); "
                  "admissible objectives: plays costing more than B are losses (any B >= 0); "
                  "probability: the energy budget. At most 2^31-1, the largest any regret "
                  "engine represents")
      ->check(integer_range(0, io::kMaxBudget));
  app->add_option("--reg-factor", args->reg_factor,
                  "Regret and admissible objectives: B = ceil(F x min budget), F a decimal >= 1 "
                  "computed exactly (default 1.25; not with --budget)");
  app->add_option("--ranking", args->ranking,
                  "--objective admissible: plain (default: every admissible strategy within the "
                  "budget) | refined (arXiv 2410.04573's ordering, no budget: winning-cooperative, "
                  "else safe-admissible, else hopeful-admissible)");
  app->add_flag("--count-graphs", args->count_graphs,
                "Regret, --algorithm fast: also count G^u / G^br as the reference does "
                "(the vi algorithm always counts: a warning there; without --objective "
                "regret or an admissible objective an error); admissible objectives on a "
                "world: count the budget-unrolled graph (game files always count it)");
  app->add_flag("--utility-zero-code", args->utility_zero_code,
                "Regret, --engine symbolic: reproduce the reference's symbolic cooperative "
                "iteration count when B + 1 is a power of two (REFERENCE-SEMANTICS 9.4); "
                "values unchanged; an error with any other objective or engine");
  add_limit_options(app, args->limits, true);
  return Command{app, [args, app] { return run_solve(*args, app); }};
}

}  // namespace quasar::cli
