// The report of a stochastic run (see solve_stochastic.hpp).
#include "cli/solve_stochastic.hpp"

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cli/resources.hpp"
#include "cli/solve_outputs.hpp"
#include "common/files.hpp"
#include "io/report.hpp"
#include "io/stochastic_strategy.hpp"
#include "play/simulate.hpp"

namespace quasar::cli {
namespace {

std::string approx(const Rational& v) {
  std::ostringstream os;
  os << v.to_string();
  if (!v.is_integer()) os << " (" << std::setprecision(10) << v.to_double() << ")";
  return os.str();
}

nlohmann::json simulation_json(const play::Simulation& s, std::uint64_t seed) {
  return {{"plays", s.plays},
          {"seed", seed},
          {"successes", s.successes},
          {"cut", s.cut},
          {"mean_energy", s.successes ? nlohmann::json(s.mean_energy) : nlohmann::json(nullptr)},
          {"energy_ci95", {s.energy_ci.low, s.energy_ci.high}},
          {"success_rate", s.success_rate},
          {"success_ci95", {s.success_ci.low, s.success_ci.high}}};
}

std::string simulation_text(const play::Simulation& s) {
  std::ostringstream os;
  os << std::setprecision(6) << "simulated:   " << s.plays << " plays: success rate "
     << s.success_rate << " (95% CI " << s.success_ci.low << " .. " << s.success_ci.high << ")";
  if (s.successes)
    os << ", mean energy " << s.mean_energy << " (95% CI " << s.energy_ci.low << " .. "
       << s.energy_ci.high << ") over the finished plays";
  if (s.cut) os << ", " << s.cut << " cut at the step limit";
  os << "\n";
  return os.str();
}

/// The sampled rollout's steps with the names of the moves, their probabilities and the
/// strategy's exact value before and after each step.
nlohmann::json rollout_json(const io::RunResult& r, const play::SampledPlay& p,
                            std::uint64_t seed) {
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const play::SampledStep& st = p.steps[i];
    const std::uint32_t t = r.mdp->out_target[st.outcome];
    const std::int64_t after = st.spent + r.mdp->choice_cost[st.choice];
    const Rational& before = io::stochastic_value(r, st.state, st.spent);
    const Rational& next = io::stochastic_value(r, t, r.budget_probability ? after : 0);
    steps.push_back({{"step", i + 1},
                     {"robot", play::format_op(r.arena, r.product->graph.choice_op[st.choice])},
                     {"cost", r.mdp->choice_cost[st.choice]},
                     {"human", io::outcome_human(r, st.choice, t)},
                     {"probability", r.mdp->out_prob[st.outcome].to_string()},
                     {"energy", after},
                     {"value_before", before.to_double()},
                     {"value_before_exact", before.to_string()},
                     {"value_after", next.to_double()},
                     {"value_after_exact", next.to_string()}});
  }
  return {{"human", "sampled"}, {"seed", seed},      {"finished", p.finished},
          {"cut", p.cut},       {"energy", p.spent}, {"steps", steps}};
}

std::string rollout_text(const io::RunResult& r, const play::SampledPlay& p, std::uint64_t seed) {
  const char* what = r.expected && r.expected->initial_almost_sure ? "expected energy still to pay"
                                                                   : "probability to finish";
  std::ostringstream os;
  os << "\nrollout (human sampled from the model, seed " << seed << "; value = " << what << "):\n";
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const play::SampledStep& st = p.steps[i];
    const std::uint32_t t = r.mdp->out_target[st.outcome];
    const std::int64_t after = st.spent + r.mdp->choice_cost[st.choice];
    os << "  " << (i + 1) << ". value " << approx(io::stochastic_value(r, st.state, st.spent))
       << ": robot " << play::format_op(r.arena, r.product->graph.choice_op[st.choice]) << " (cost "
       << r.mdp->choice_cost[st.choice] << "), human " << io::outcome_human(r, st.choice, t)
       << " (probability " << r.mdp->out_prob[st.outcome].to_string() << "), energy " << after
       << "\n";
  }
  os << "  end: "
     << (p.finished ? "task finished"
         : p.cut    ? "cut at --max-steps"
                    : "task not finished")
     << ", energy " << p.spent << ", value "
     << approx(io::stochastic_value(r, p.end, r.budget_probability ? p.spent : 0)) << "\n";
  return os.str();
}

}  // namespace

int report_stochastic_run(const io::RunResult& r, const StochasticReportArgs& a) {
  std::optional<play::Simulation> sim;
  if (a.simulate) {
    play::SimulateOptions so;
    so.plays = a.simulate;
    so.seed = a.seed;
    sim = r.expected ? play::simulate_expected(*r.mdp, *r.expected, so)
                     : play::simulate_budget(*r.mdp, *r.budget_probability, so);
  }
  const auto& check = r.stochastic_check;
  std::optional<play::SampledPlay> rollout;
  if (a.rollout && r.winning())
    rollout = play::sample_play(*r.mdp, r.expected ? &*r.expected : nullptr,
                                r.budget_probability ? &*r.budget_probability : nullptr, a.seed,
                                a.max_steps);
  // Strategy files: written atomically, then (--verify) read back and re-checked.
  std::vector<std::string> written;
  std::vector<synth::StochasticCheck> file_checks;
  for (const auto& path : a.strategy_out) {
    const std::string text = io::stochastic_strategy_json(r).dump(1) + "\n";
    write_file_atomic(path, text);
    written.push_back(path);
    if (a.verify)
      file_checks.push_back(io::check_stochastic_strategy_file(r, nlohmann::json::parse(text)));
  }
  if (a.json) {
    nlohmann::json j = io::result_json(r);
    for (const auto& n : a.notes) j["warnings"].push_back(n);
    if (sim) j["simulation"] = simulation_json(*sim, a.seed);
    if (rollout) j["rollout"] = rollout_json(r, *rollout, a.seed);
    j["strategy_files"] = written;
    nlohmann::json fc = nlohmann::json::array();
    for (const auto& c : file_checks) fc.push_back({{"ok", c.ok}, {"message", c.message}});
    if (!file_checks.empty()) j["strategy_file_checks"] = fc;
    j["memory_mb"] = peak_memory_mb();
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
  } else {
    std::ostringstream os;
    const io::Scenario& sc = r.scenario;
    if (!sc.name.empty()) os << "scenario:    " << sc.name << "\n";
    const bool symbolic = sc.engine == synth::Engine::symbolic;
    os << "objective:   " << io::to_string(sc.objective)
       << " (stochastic human: P = " << r.human.intervention.to_string() << "), engine "
       << io::to_string(sc.engine) << ", " << (symbolic ? "decision diagrams propose, " : "")
       << (r.expected ? "exact policy iteration" : "exact backward recursion over the energy spent")
       << "\n";
    if (r.expected && r.expected->initial_almost_sure) {
      os << "value:       " << approx(r.expected->value())
         << " (least expected energy over the strategies that finish with probability 1)\n";
    } else if (r.expected) {
      os << "value:       none: no strategy finishes with probability 1; the best finishes "
            "with probability "
         << approx(r.expected->max_probability()) << "\n";
    } else {
      os << "value:       " << approx(r.budget_probability->value())
         << " (greatest probability to finish with energy <= " << r.budget_probability->budget
         << ")\n";
    }
    os << "game:        " << r.game->graph.num_states() << " states; product "
       << r.product->graph.num_states() << " states, " << r.mdp->num_choices() << " choices, "
       << r.mdp->out_target.size() << " outcomes (DFA: " << r.dfa.num_states() << " states)\n";
    if (r.expected)
      os << "iterations:  " << r.expected->policy_iterations << " exact policy evaluations\n";
    const auto& sym = r.expected ? r.expected->symbolic : r.budget_probability->symbolic;
    if (sym)
      os << "symbolic:    " << sym->value_rounds << " ADD rounds; lower bound "
         << (sym->lower_bound ? approx(*sym->lower_bound) : std::string("inf"))
         << (sym->exact_model ? "" : " (of the uniform ADD model, not a bound here)")
         << (r.expected ? (sym->proposal_optimal ? "; its policy was optimal"
                                                 : "; policy iteration improved its policy")
                        : "")
         << "\n";
    os << time_line(r);
    if (check) os << verified_line(check->ok, check->message);
    for (std::size_t i = 0; i < written.size(); ++i) {
      os << "strategy:    written to " << written[i] << "\n";
      if (i < file_checks.size())
        os << "             re-checked from the file: "
           << verified_line(file_checks[i].ok, file_checks[i].message).substr(13);
    }
    if (sim) os << simulation_text(*sim);
    if (a.rollout && !r.winning()) os << "rollout:     none (no strategy finishes)\n";
    if (rollout) os << rollout_text(r, *rollout, a.seed);
    std::cout << os.str();
  }
  for (const auto& c : file_checks)
    if (!c.ok) {
      std::cerr << "quasar: internal error: the strategy file does not check: " << c.message
                << "\n";
      return 1;
    }
  if (check && !check->ok) {
    std::cerr << "quasar: internal error: stochastic strategy verification failed: "
              << check->message << "\n";
    return 1;
  }
  if (rollout && rollout->cut) {
    std::cerr << "quasar: the sampled rollout did not finish within --max-steps " << a.max_steps
              << "\n";
    return 3;
  }
  return r.winning() ? 0 : 2;
}

}  // namespace quasar::cli
