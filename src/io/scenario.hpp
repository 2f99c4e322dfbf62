// quasar::io scenarios — everything `quasar solve` needs, from a JSON file or flags.
//
// JSON keys (all optional except problem and task; paths relative to the file):
//   "name": "aria-lab"                       free text
//   "domain": "domain.pddl", "problem": "problem.pddl"   (domain default: default_domain)
//   "task": "F(p01 & p22)"                    LTLf formula (Spot syntax)
//   "aliases": {"p01": "on(b0,l1)"}           proposition aliases
//   "alias_pij": true                         the reference's pij ≡ on(bi,lj) for every atom
//   "human": {"prefixes": ["human"], "names": []}   which actions are the human's
//   "turns": "reactive" | "sequential" | "alternating"
//   "human_bound": 3                          human-intervention bound K
//   "weight": 3                               weighting factor f (the domain's (weight);
//                                             default: the problem's value, else 3)
//   "facts": ["support(l0)", "top(l2)"]        static atoms added to the problem's :init
//                                             (typed, of static predicates: docs/modelling.md)
//   "set": {"weight": 3}                      numeric overrides (as --set NAME=VALUE)
//   "unit_costs": true                        every robot action costs 1 (§8.1 games)
//   "objective": "minmax" | "coop" | "qual" | "regret" | "expected" | "probability" | ...
//   "budget": 10  |  "reg_factor": 1.25      regret budget B, or B = ceil(F x min budget)
//                                             (default F = 1.25; not both); probability:
//                                             the energy budget B
//   "human_model": "adversarial" | "stochastic"   stochastic: the human passes with
//                                             probability 1 - P, else picks an enabled
//                                             intervention by weight (expected / probability)
//   "intervention_probability": 0.5           P (a decimal or "1/3", read exactly)
//   "human_weights": {"human-move": 2}        weight per human action schema (default 1)
//   "engine": "auto" | "explicit" | "symbolic", "tr": "monolithic" | "partitioned"
//   "algorithm": explicit "vi" | "dijkstra"; symbolic "vi" | "cost-layered";
//                regret: "vi" (the reference pipeline) | "fast" (explicit only; the
//                explicit default: synth/registry.hpp)
//   "ltlf_backend": "native" | "mona"
//   "empty_trace": "reject" | "accept"         does the task's DFA accept the empty trace
//                                             (accept: iff the formula holds on it, as
//                                             LTLf2DFA/MONA count it; default reject)
//   "product": "full" | "reachable"           explicit engine: solve on every (s, z) pair as
//                                             the reference does (exact iteration counts;
//                                             default for vi) or on the reachable product
//                                             (default for dijkstra); same values
//   "explicit_store": "compact" | "graph"    explicit engine: human responses stored per
//                                             base state, product never built (default for
//                                             vi) or the materialized game and product (the
//                                             oracle; dijkstra always uses it); same results
//   "expect": {"value": 12, "iterations": 16}  reference numbers (checked by the e2e tests);
//             regret: "value" = the regret, also "min_budget", "budget"
//   "labels": {"b0": "A"}                     a label per object, drawn by `quasar view`
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/rational.hpp"
#include "synth/solution.hpp"

namespace quasar::io {

using Algorithm = settings::Algorithm;  // names: common/settings.hpp

/// The largest regret budget B accepted (--budget, "budget", the Python budget=): the fast
/// engine's limit (the explicit vi one's is 2^32 - 2; the symbolic one's, 2^30 - 1, is its
/// own error), so that a larger value is an error before any work instead of a saturated
/// or wrapped number.
inline constexpr std::int64_t kMaxBudget = (std::int64_t{1} << 31) - 1;

/// A weighting factor must be an integer in [1, 2^53] (docs/modelling.md): larger ones are
/// not exact in the double that carries them.
inline bool valid_weight(double w) {
  return w >= 1 && w <= 9007199254740992.0 &&
         w == static_cast<double>(static_cast<std::int64_t>(w));
}

struct Scenario {
  std::string name;
  std::string source;  ///< the scenario file, if any
  std::string domain;  ///< resolved path
  std::string problem;
  std::string task;
  std::map<std::string, std::string> aliases;
  bool alias_pij = false;
  std::vector<std::string> human_prefixes{"human"};
  std::vector<std::string> human_names;
  std::string turns = "reactive";
  std::optional<std::uint32_t> human_bound;
  std::optional<double> weight;
  std::vector<std::string> facts;
  std::map<std::string, double> set;
  bool unit_costs = false;
  synth::Objective objective = synth::Objective::minmax;
  synth::Engine engine = synth::Engine::automatic;  ///< auto: synth/engine_choice.hpp
  synth::TrMode tr = synth::TrMode::partitioned;
  /// nullopt: the registry's default for the objective and engine (synth/registry.hpp).
  std::optional<Algorithm> algorithm;
  std::string ltlf_backend = "native";
  std::string empty_trace = "reject";
  std::optional<settings::ProductDomain> product;  ///< nullopt: the solver's default
  std::optional<std::int64_t> budget;              ///< regret budget B (wins over reg_factor)
  /// Where the budget came from, for messages: "--budget" or "\"budget\" (FILE)".
  std::string budget_name = "--budget";
  std::string reg_factor;  ///< regret factor as written; "" = 1.25
  /// The human model (unset: adversarial, or stochastic for the stochastic objectives),
  /// P (unset: 1/2) and the weights per human action schema (lower case).
  std::optional<settings::HumanModel> human_model;
  std::optional<Rational> intervention_probability;
  std::map<std::string, Rational> human_weights;
  /// nullopt: the solver's (compact for vi, graph for dijkstra and the others).
  std::optional<settings::ExplicitStore> explicit_store;
  /// Symbolic state-bit order (command line only); nullopt: automatic.
  std::optional<settings::StateOrder> state_order;
  /// Reference numbers, if the file states them (not used by the solver).
  std::optional<std::int64_t> expect_value;  ///< -1 = "no winning strategy"
  std::optional<std::uint32_t> expect_iterations;
  std::optional<std::int64_t> expect_min_budget, expect_budget;
  /// What resolving the settings changed (e.g. an algorithm the chosen objective has no
  /// solver for): warnings the run reports.
  std::vector<std::string> notes;
  /// Display labels per object (e.g. the letter on a box); only the viewer reads them.
  std::map<std::string, std::string> labels;
};

/// The shipped domain for a turn model: domains/franka-hri-alternating.pddl for
/// "alternating", domains/franka-hri.pddl otherwise, in domains_dir().
std::string default_domain(const std::string& turns);
/// Where the shipped domains are: $QUASAR_DOMAINS_DIR if set; else, for an installed
/// quasar, the nearest <prefix>/share/quasar/domains above the executable or library that
/// holds this code; else the source tree this build was configured from.
std::string domains_dir();

/// After the engine and/or the objective were changed without naming an algorithm: a
/// scenario algorithm that the new (objective, engine) has no solver for is replaced as
/// synth::settle_algorithm says (the registry's table), and the change is added to
/// sc.notes. (Defined in pipeline.cpp, with resolved_algorithm: they read the registry.)
void settle_algorithm(Scenario& sc);

/// The algorithm a run of `sc` uses: the named one, else the registry's default for its
/// objective and engine.
Algorithm resolved_algorithm(const Scenario& sc);

/// Reads a scenario file. Errors: Error(io) if unreadable, Error(input) with the file
/// position for malformed JSON or bad values.
Scenario load_scenario(const std::string& path);
/// Parses scenario JSON text; relative paths are resolved against base_dir.
Scenario parse_scenario(const std::string& text, const std::string& base_dir,
                        const std::string& source_name);

// Thin wrappers over settings::parse / settings::name (the one name table).
synth::Objective parse_objective(const std::string& s);
synth::Engine parse_engine(const std::string& s);
synth::TrMode parse_tr(const std::string& s);
Algorithm parse_algorithm(const std::string& s);
const char* to_string(synth::Objective o);
const char* to_string(synth::Engine e);
const char* to_string(synth::TrMode t);
const char* to_string(Algorithm a);

}  // namespace quasar::io
