// The report of a stochastic run (see solve_stochastic.hpp).
#include "cli/solve_stochastic.hpp"

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cli/resources.hpp"
#include "cli/solve_outputs.hpp"
#include "io/report.hpp"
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
  if (a.json) {
    nlohmann::json j = io::result_json(r);
    for (const auto& n : a.notes) j["warnings"].push_back(n);
    if (sim) j["simulation"] = simulation_json(*sim, a.seed);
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
    if (sim) os << simulation_text(*sim);
    std::cout << os.str();
  }
  if (check && !check->ok) {
    std::cerr << "quasar: internal error: stochastic strategy verification failed: "
              << check->message << "\n";
    return 1;
  }
  return r.winning() ? 0 : 2;
}

}  // namespace quasar::cli
