#pragma once
// The checks `quasar view` makes before it writes a page: every key the page's script and
// the DOT writer read has the type they expect, so a file view accepts never makes the page
// throw in the browser and never reaches a raw json type_error. An error names the file and
// the key path ("steps"[2]."human").
#include <nlohmann/json.hpp>
#include <string>

namespace quasar::io {

/// A `quasar-play` object (format "quasar-play", version 1); also the `witness_play` of a
/// counter-strategy file. Throws Error(input) naming `source` and the key.
void check_play_file(const nlohmann::json& j, const std::string& source);

/// A `quasar-strategy/1` or `quasar-regret-strategy/1` object: states are objects with
/// unique non-negative integer ids, and every successor's "to" is one of them.
void check_strategy_file(const nlohmann::json& j, const std::string& source);

/// A `quasar-counter-strategy/1` object: its `witness_play` passes check_play_file.
void check_counter_strategy_file(const nlohmann::json& j, const std::string& source);

enum class ViewInput { play, counter_strategy, strategy };

/// Which file `quasar view` was given, by its "format", after the check above for that
/// kind; an unknown or missing "format" is an Error(input) naming the ones view reads.
ViewInput check_view_input(const nlohmann::json& j, const std::string& source);

}  // namespace quasar::io
