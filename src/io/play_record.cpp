// Play records as JSON (see play_record.hpp). The HTML pages are in play_page.cpp.
#include "io/play_record.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "io/json_text.hpp"
#include "io/scenario.hpp"
#include "io/view_check.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

json value_json(dd::Value v) {
  return v == dd::kInf ? json(nullptr) : json(v);
}

bool has_type(const pddl::Object& o, const char* t) {
  return std::find(o.types.begin(), o.types.end(), t) != o.types.end();
}

/// The manipulation view of a task (boxes on locations, franka-hri style), if it has one.
struct World {
  bool manipulation = false;
  std::vector<std::string> boxes;
  json locations = json::array();
};

World world_of(const pddl::Task& task) {
  World w;
  for (const auto& o : task.objects) {
    if (has_type(o, "box")) {
      w.boxes.push_back(o.name);
    } else if (has_type(o, "location") && o.name != "ee") {
      const char* region = has_type(o, "hbox_loc")  ? "human"
                           : has_type(o, "box_loc") ? "robot"
                                                    : "else";
      w.locations.push_back({{"name", o.name}, {"region", region}});
    }
  }
  bool on = false;
  for (const auto& a : task.atoms) on = on || (a.predicate == "on" && a.args.size() == 2);
  w.manipulation = on && !w.boxes.empty() && !w.locations.empty();
  return w;
}

json state_json(const game::Arena& arena, const game::ExplicitGame& game, const World& w,
                const play::Position& p, const std::vector<std::string>& memory) {
  const auto& task = arena.task;
  const std::span<const std::uint32_t> vals = game.values(p.game_state);
  json atoms = json::array();
  json boxes = json::object();
  json robot = {{"at", nullptr}, {"holding", nullptr}, {"heading_to", nullptr}};
  std::string ready_at, holding_at, heading;
  for (std::uint32_t a : game::true_atoms(task, vals)) {
    const auto& atom = task.atoms[a];
    atoms.push_back(game::atom_name(atom));
    if (atom.predicate == "on" && atom.args.size() == 2) boxes[atom.args[0]] = atom.args[1];
    if (atom.predicate == "ready" && atom.args.size() == 1) ready_at = atom.args[0];
    if (atom.predicate == "holding" && atom.args.size() == 1) holding_at = atom.args[0];
    if (atom.predicate == "to-obj" && atom.args.size() == 1) heading = atom.args[0];
  }
  json s{{"atoms", atoms}, {"dfa", p.dfa_state}};
  if (game.num_vars > task.variables.size()) s["k"] = vals.back();
  // The strategy's memory words by name (regret: "u", "b").
  for (std::size_t i = 0; i < memory.size(); ++i) s[memory[i]] = value_json(p.memory.word[i]);
  if (w.manipulation) {
    s["boxes"] = boxes;
    if (!ready_at.empty()) robot["at"] = ready_at;
    if (!holding_at.empty()) {
      robot["at"] = holding_at;
      for (auto it = boxes.begin(); it != boxes.end(); ++it)
        if (it.value() == "ee") robot["holding"] = it.key();
    }
    if (!heading.empty()) {
      robot["heading_to"] = heading;
      if (boxes.contains(heading)) robot["at"] = boxes[heading];
    }
    s["robot"] = robot;
  }
  return s;
}

json op_json(const game::Arena& arena, std::uint32_t op, std::int64_t cost) {
  const auto& o = arena.task.operators.at(op);
  return {{"name", game::operator_name(o)}, {"action", o.name}, {"args", o.args}, {"cost", cost}};
}

/// The box moves of a human operator: its effects that put a box on a location.
json human_json(const game::Arena& arena, std::uint32_t op, const json& before_boxes) {
  if (op == game::kNoMove) return "pass";
  const auto& task = arena.task;
  const auto& o = task.operators.at(op);
  json moves = json::array();
  for (const auto& e : o.effects) {
    const std::int32_t a = task.variables.at(e.var).atom.at(e.value);
    if (a < 0) continue;
    const auto& atom = task.atoms[std::size_t(a)];
    if (atom.predicate != "on" || atom.args.size() != 2) continue;
    const std::string& box = atom.args[0];
    moves.push_back({{"box", box},
                     {"from", before_boxes.contains(box) ? before_boxes[box] : json(nullptr)},
                     {"to", atom.args[1]}});
  }
  return {{"name", game::operator_name(o)}, {"action", o.name}, {"args", o.args}, {"moves", moves}};
}

}  // namespace

std::string state_summary(const game::Arena& arena, const game::ExplicitGame& game,
                          std::uint32_t game_state) {
  const World w = world_of(arena.task);
  if (!w.manipulation) return play::format_state(arena, game, game_state);
  const json s = state_json(arena, game, w, {game_state, 0, {}}, {});
  std::string out;
  for (const auto& l : w.locations) {
    std::string here;
    for (const auto& b : w.boxes)
      if (s["boxes"].value(b, std::string()) == l["name"].get<std::string>())
        here += (here.empty() ? "" : ",") + b;
    out += l["name"].get<std::string>() + ":" + (here.empty() ? "-" : here) + " ";
  }
  const json& r = s["robot"];
  out += "| robot ";
  if (r["holding"].is_string())
    out += "holds " + r["holding"].get<std::string>() + " at " + r["at"].get<std::string>();
  else if (r["heading_to"].is_string())
    out += "at " + r["heading_to"].get<std::string>() + ", about to grasp it";
  else if (r["at"].is_string())
    out += "ready at " + r["at"].get<std::string>();
  if (game.num_vars > arena.task.variables.size()) out += " | k=" + s["k"].dump();
  return out;
}

json play_json(const game::Arena& arena, const game::ExplicitGame& game, const play::Play& play,
               const PlayMeta& meta) {
  const World w = world_of(arena.task);
  json world{{"kind", w.manipulation ? "manipulation" : "generic"}};
  if (w.manipulation) {
    world["locations"] = w.locations;
    json boxes = json::array();
    for (const auto& b : w.boxes) {
      auto it = meta.labels.find(b);
      boxes.push_back({{"name", b}, {"label", it == meta.labels.end() ? b : it->second}});
    }
    world["boxes"] = boxes;
  }
  // Values of intermediate states come from the steps (the model is not kept here).
  json initial = state_json(arena, game, w, play.initial, play.memory);
  initial["value"] = value_json(play.initial_value);
  initial["accepting"] = play.steps.empty() && play.finished;
  json steps = json::array();
  json prev_boxes = initial.value("boxes", json::object());
  for (std::size_t i = 0; i < play.steps.size(); ++i) {
    const play::Step& s = play.steps[i];
    json after = state_json(arena, game, w, s.after, play.memory);
    after["value"] = value_json(s.value_after);
    const bool last = i + 1 == play.steps.size();
    after["accepting"] = last && play.finished;
    json optimal = json::array();
    for (std::uint32_t op : s.optimal) optimal.push_back(play::format_op(arena, op));
    steps.push_back({{"index", i + 1},
                     {"robot", op_json(arena, s.robot_op, s.cost)},
                     {"human", human_json(arena, s.human_op, prev_boxes)},
                     {"cost", s.cost},
                     {"cost_so_far", s.cost_so_far},
                     {"value_before", value_json(s.value_before)},
                     {"robot_value", value_json(s.robot_value)},
                     {"value_after", value_json(s.value_after)},
                     {"optimal", optimal},
                     {"after", after}});
    prev_boxes = after.value("boxes", json::object());
  }
  json j{{"format", "quasar-play"},
         {"version", 1},
         {"scenario", meta.scenario},
         {"task", meta.task},
         {"objective", to_string(play.objective)},
         {"regret", play.regret},
         {"world", world},
         {"initial_value", value_json(play.initial_value)},
         {"initial", initial},
         {"steps", steps},
         {"finished", play.finished},
         {"end", play.end},
         {"total_cost", play.total_cost()}};
  if (auto r = play.play_regret()) j["play_regret"] = value_json(*r);
  return j;
}

std::unique_ptr<synth::Strategy> run_strategy(const RunResult& run) {
  if (!run.game) throw Error(ErrorKind::usage, "play: the run has no explicit game");
  if (run.regret) return synth::regret_strategy(*run.game, run.dfa_view, *run.regret);
  if (run.admissible) {
    if (!run.product || !run.turn_game)
      throw Error(ErrorKind::internal, "play: the admissible run has no product game");
    return synth::admissible_strategy(*run.game, run.dfa_view, *run.product, *run.turn_game,
                                      *run.admissible);
  }
  if (!run.solution) throw Error(ErrorKind::usage, "play: the run has no solution");
  return synth::solution_strategy(*run.game, run.dfa_view, *run.solution);
}

json play_json(const RunResult& run, const play::Play& play) {
  const Scenario& sc = run.scenario;
  json j = play_json(run.arena, *run.game, play, {sc.name, sc.task, sc.labels});
  if (!run.playable()) return j;
  // What `play`'s `?` says, per step: each human response with the strategy's value after
  // it, whether it matters (raises the value above what passing leads to) and by how much.
  const auto strategy = run_strategy(run);
  for (std::size_t i = 0; i < play.steps.size(); ++i) {
    const play::Step& s = play.steps[i];
    const auto resp = play::responses(*strategy, s.before, s.robot_op);
    const auto fx = play::response_effects(resp);
    json list = json::array();
    json& step = j["steps"][i];
    for (std::size_t r = 0; r < resp.size(); ++r) {
      list.push_back({{"human", resp[r].human_op == game::kNoMove
                                    ? std::string("pass")
                                    : play::format_op(run.arena, resp[r].human_op)},
                      {"value", value_json(resp[r].value)},
                      {"matters", fx[r].matters},
                      {"by", value_json(fx[r].by)}});
      if (resp[r].human_op == s.human_op) step["raises_by"] = value_json(fx[r].by);
    }
    step["responses"] = list;
  }
  return j;
}

json autoplay_json(const RunResult& run, play::HumanPolicy policy, std::uint64_t seed,
                   std::uint32_t max_steps) {
  if (!run.playable())
    throw Error(ErrorKind::usage, "play: no winning strategy, so the robot has nothing to play");
  const auto strategy = run_strategy(run);
  return play_json(run, play::autoplay(*strategy, policy, seed, max_steps));
}

bool is_play_json(const json& j) {
  return j.is_object() && j.value("format", std::string()) == "quasar-play";
}

bool is_strategy_json(const json& j) {
  return j.is_object() && j.contains("states") && j["states"].is_array() && j.contains("objective");
}

namespace {
void validate_play(const json& j, const std::string& source) {
  if (!is_play_json(j))
    throw Error(ErrorKind::input, SourceLoc{source, 0, 0},
                "not a quasar play file (no \"format\": \"quasar-play\")");
  check_play_file(j, source);
}
}  // namespace

json parse_play_json(const std::string& text, const std::string& source) {
  json j = parse_json_text(text, source);
  validate_play(j, source);
  return j;
}

json load_play_json(const std::string& path) {
  json j = read_json_file(path, "play file");
  validate_play(j, path);
  return j;
}

}  // namespace quasar::io
