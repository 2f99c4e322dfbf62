// quasar::io solver table — the registry (synth/registry.hpp) as `quasar solve
// --list-engines` prints it: text for people, JSON (format quasar-engines/1, docs/formats.md)
// for scripts such as bench/figures/figures.py.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "synth/registry.hpp"

namespace quasar::io {

inline constexpr const char* kEnginesFormat = "quasar-engines/1";

/// The `quasar solve` flags that select `row` (--engine, --algorithm, --explicit-store).
std::vector<std::string> solver_flags(const synth::SolverRow& row);

/// Every registry row: name, engine, algorithm, store, objectives, defaults, product,
/// needs_game, budget, iterations (null: none), summary and flags.
nlohmann::json solver_table_json();

/// The --algorithm help: per engine, each algorithm with the objectives it solves, and the
/// defaults (all from the table).
std::string algorithm_help();

/// One block per row, for people.
std::string solver_table_text();

}  // namespace quasar::io
