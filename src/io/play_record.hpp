// quasar::io play records and pages: a Play as JSON (what `quasar play --record` writes and
// `quasar view` reads) and the self-contained HTML replay page (inline SVG, CSS and JS;
// nothing fetched from the network), plus the strategy page of `quasar view strategy.json`.
//
// Play JSON ("format": "quasar-play", "version": 1):
//   "scenario", "task", "objective", "regret" (bool), "finished", "end", "total_cost",
//   "play_regret" (regret plays), "initial_value",
//   "world": {"kind": "manipulation"|"generic", "locations": [{"name", "region":
//             "robot"|"human"|"else"}], "boxes": [{"name", "label"}]},
//   "initial": STATE, "steps": [{"index", "robot": {"name", "action", "args", "cost"},
//             "human": "pass" | {"name", "action", "args", "moves": [{"box","from","to"}]},
//             "cost", "cost_so_far", "value_before", "robot_value", "value_after",
//             "optimal": [names], "after": STATE}]
//   STATE = {"atoms": [...], "dfa", the strategy's memory words by name ("u", "b" for
//            regret; "cost", "promise", "lock" for admissible objectives),
//            "boxes"?: {box: location}, "robot"?: {"at", "holding", "heading_to"}}
// Values are integers or null (= infinity).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "game/arena.hpp"
#include "io/pipeline.hpp"
#include "play/play.hpp"

namespace quasar::io {

struct PlayMeta {
  std::string scenario;                       ///< scenario name
  std::string task;                           ///< the LTLf formula
  std::map<std::string, std::string> labels;  ///< display label per object
};

nlohmann::json play_json(const game::Arena& arena, const game::ExplicitGame& game,
                         const play::Play& play, const PlayMeta& meta);

/// The strategy of a run through the strategy contract (regret, admissible or the
/// Solution's); Error(usage) when the run has no explicit game. Refers to `run`, which must
/// outlive it.
std::unique_ptr<synth::Strategy> run_strategy(const RunResult& run);
/// play_json with the run's arena, game and scenario (name, task, labels).
nlohmann::json play_json(const RunResult& run, const play::Play& play);

/// play_json of the robot's strategy played against a human policy (play::autoplay): what
/// `solve --html` shows and the façade's Result::play_json returns. Error(usage) when the run
/// has no winning strategy or no explicit game.
nlohmann::json autoplay_json(const RunResult& run, play::HumanPolicy policy, std::uint64_t seed = 0,
                             std::uint32_t max_steps = 1000);

/// One line for a terminal: in a manipulation world the boxes by location and the robot
/// ("l0:b1 l1:- l6:- l7:- else:b0 | robot holds b2 at l3"), else the true atoms.
std::string state_summary(const game::Arena& arena, const game::ExplicitGame& game,
                          std::uint32_t game_state);

/// Reads a play file written by play_json; Error(io) if unreadable, Error(input) naming
/// file:line:column for malformed JSON, or the missing key.
nlohmann::json load_play_json(const std::string& path);
/// Same checks on text already read (source = name for messages).
nlohmann::json parse_play_json(const std::string& text, const std::string& source);

/// The replay page of a play JSON (as play_json writes it).
std::string play_html(const nlohmann::json& play);

/// The strategy page of a strategy JSON (strategy_writer.hpp's format): a searchable
/// table of states; `svg` (Graphviz output, may be empty) is inlined, `note` shown above.
std::string strategy_html(const nlohmann::json& strategy, const std::string& svg,
                          const std::string& note);

/// Graphviz digraph of a strategy JSON (one node per state, edges labelled by the human's
/// response); the caller decides what is small enough to draw.
std::string strategy_json_dot(const nlohmann::json& strategy);

/// Whether a JSON document is a play record (else: a strategy file, or neither).
bool is_play_json(const nlohmann::json& j);
bool is_strategy_json(const nlohmann::json& j);

}  // namespace quasar::io
