// quasar::io the strategy file of the stochastic objectives (`solve --objective expected |
// probability --strategy-out FILE.json`, format quasar-stochastic-strategy/1, docs/formats.md)
// and its re-check: the file alone (positions named by their game-state values and DFA
// state, the action by operator) is mapped back onto a run's product and handed to the
// independent checker (synth/stochastic_check.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include "io/pipeline.hpp"

namespace quasar::io {

inline constexpr const char* kStochasticStrategyFormat = "quasar-stochastic-strategy/1";

/// The name of the human's move from product choice `choice` to product state `target`
/// (the first such response; "pass" for the pass).
std::string outcome_human(const RunResult& run, std::uint32_t choice, std::uint32_t target);

/// The strategy's exact value at (product state, energy spent): the expected energy still
/// to pay, or the probability to finish (within the budget).
const Rational& stochastic_value(const RunResult& run, std::uint32_t state, std::int64_t spent);

/// The positions the run's strategy reaches from the start (expected: product states;
/// probability: (product state, energy spent)), each with its exact value, its action and
/// its successors with their probabilities. Error(usage) for a run that is not stochastic.
nlohmann::json stochastic_strategy_json(const RunResult& run);

/// Reads a stochastic strategy file back onto `run` (the same world, task and human) and
/// runs the stochastic checker on the strategy it describes with the values it claims.
/// A file that does not fit the run (format, objective, P, budget, a position or action
/// the run's product lacks) is a failed check naming what does not fit.
synth::StochasticCheck check_stochastic_strategy_file(const RunResult& run,
                                                      const nlohmann::json& file,
                                                      const Deadline& deadline = {});

}  // namespace quasar::io
