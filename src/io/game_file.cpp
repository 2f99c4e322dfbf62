// Explicit game files (game_file.hpp).
#include "io/game_file.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "io/json_text.hpp"
#include "synth/explicit.hpp"
#include "synth/registry.hpp"
#include "synth/regret.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

constexpr std::int64_t kMaxWeight = std::int64_t(1) << 40;

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw Error(ErrorKind::input, SourceLoc{source, 0, 0}, key + ": " + what);
}

void only_keys(const json& j, const std::set<std::string>& keys, const std::string& source,
               const std::string& where) {
  for (const auto& [k, v] : j.items())
    if (!keys.count(k)) {
      std::string list;
      for (const auto& x : keys) list += (list.empty() ? "" : ", ") + x;
      fail(source, where + (where.empty() ? "" : ".") + k, "unknown key (expected " + list + ")");
    }
}

const json& member(const json& j, const char* key, const std::string& source,
                   const std::string& where) {
  if (!j.contains(key)) fail(source, where + (where.empty() ? "" : ".") + key, "missing");
  return j.at(key);
}

std::string string_of(const json& j, const std::string& source, const std::string& key) {
  if (!j.is_string()) fail(source, key, "must be a string");
  return j.get<std::string>();
}

bool bool_of(const json& j, const std::string& source, const std::string& key) {
  if (!j.is_boolean()) fail(source, key, "must be true or false");
  return j.get<bool>();
}

std::int64_t weight_of(const json& j, const std::string& source, const std::string& key) {
  if (j.is_number_unsigned()) {
    if (j.get<std::uint64_t>() > std::uint64_t(kMaxWeight)) fail(source, key, "exceeds 2^40");
    return std::int64_t(j.get<std::uint64_t>());
  }
  if (j.is_number_integer()) fail(source, key, "must be >= 0 (costs are non-negative)");
  if (j.is_number()) fail(source, key, "must be an integer (got " + j.dump() + ")");
  fail(source, key, "must be a non-negative integer");
}

/// The state names of a list ("initial" / "accepting"); a single string is a list of one.
std::vector<std::uint32_t> name_list(const json& j, const std::map<std::string, std::uint32_t>& id,
                                     const std::string& source, const std::string& key) {
  std::vector<std::uint32_t> out;
  const json list = j.is_string() ? json::array({j}) : j;
  if (!list.is_array()) fail(source, key, "must be a list of state names");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const std::string name = string_of(list[i], source, k);
    const auto it = id.find(name);
    if (it == id.end()) fail(source, k, "unknown state '" + name + "'");
    out.push_back(it->second);
  }
  return out;
}

}  // namespace

bool is_game_json(const json& j) {
  if (!j.is_object()) return false;
  if (j.contains("format")) return j["format"].is_string() && j["format"] == kGameFormat;
  return j.contains("states") && j.contains("edges");
}

bool is_game_file(const std::string& path) {
  // Only a regular file is sniffed: a device or FIFO would be read forever (the scenario
  // loader then reports it as "not a regular file").
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".tra") == 0) return true;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  const json j = json::parse(ss.str(), nullptr, /*allow_exceptions=*/false);
  return !j.is_discarded() && is_game_json(j);
}

game::TurnGame parse_game_json(const json& j, const std::string& source) {
  if (!j.is_object()) fail(source, "(top level)", "a game file is a JSON object");
  only_keys(j, {"format", "description", "name", "states", "edges", "initial", "accepting"}, source,
            "");
  if (j.contains("format") && !(j["format"].is_string() && j["format"] == kGameFormat))
    fail(source, "format", "expected \"" + std::string(kGameFormat) + "\"");
  const json& states = member(j, "states", source, "");
  if (!states.is_array() || states.empty()) fail(source, "states", "must be a non-empty list");
  std::vector<std::string> names;
  std::vector<std::uint8_t> eve, acc, init;
  std::map<std::string, std::uint32_t> id;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string at = "states[" + std::to_string(i) + "]";
    const json& s = states[i];
    if (!s.is_object()) fail(source, at, "must be an object");
    only_keys(s, {"name", "player", "accepting", "init"}, source, at);
    const std::string name = string_of(member(s, "name", source, at), source, at + ".name");
    if (name.empty()) fail(source, at + ".name", "must not be empty");
    if (!id.emplace(name, std::uint32_t(names.size())).second)
      fail(source, at + ".name", "duplicate state name '" + name + "'");
    const std::string player = string_of(member(s, "player", source, at), source, at + ".player");
    if (player != "eve" && player != "adam")
      fail(source, at + ".player",
           "must be \"eve\" (robot) or \"adam\" (human), got \"" + player + "\"");
    names.push_back(name);
    eve.push_back(player == "eve");
    acc.push_back(s.contains("accepting") && bool_of(s["accepting"], source, at + ".accepting"));
    init.push_back(s.contains("init") && bool_of(s["init"], source, at + ".init"));
  }
  std::vector<game::TurnEdge> edges;
  const json& ej = member(j, "edges", source, "");
  if (!ej.is_array()) fail(source, "edges", "must be a list");
  for (std::size_t i = 0; i < ej.size(); ++i) {
    const std::string at = "edges[" + std::to_string(i) + "]";
    const json& e = ej[i];
    if (!e.is_object()) fail(source, at, "must be an object");
    only_keys(e, {"src", "dst", "weight"}, source, at);
    std::uint32_t ends[2];
    const char* keys[2] = {"src", "dst"};
    for (int x = 0; x < 2; ++x) {
      const std::string k = at + "." + keys[x];
      const std::string name = string_of(member(e, keys[x], source, at), source, k);
      const auto it = id.find(name);
      if (it == id.end()) fail(source, k, "unknown state '" + name + "'");
      ends[x] = it->second;
    }
    edges.push_back(
        {ends[0], ends[1], weight_of(member(e, "weight", source, at), source, at + ".weight")});
  }
  // The initial state: the "initial" list and the states' init flags must agree.
  std::vector<std::uint32_t> initial;
  for (std::uint32_t s = 0; s < init.size(); ++s)
    if (init[s]) initial.push_back(s);
  if (j.contains("initial")) {
    const auto listed = name_list(j["initial"], id, source, "initial");
    if (!initial.empty() &&
        std::set(listed.begin(), listed.end()) != std::set(initial.begin(), initial.end()))
      fail(source, "initial", "disagrees with the states' \"init\" flags");
    initial = listed;
  }
  if (initial.empty())
    fail(source, "initial", "no initial state (give \"initial\" or a state with \"init\": true)");
  if (std::set(initial.begin(), initial.end()).size() > 1)
    fail(source, "initial", "several initial states; a game has one");
  if (j.contains("accepting")) {
    const auto listed = name_list(j["accepting"], id, source, "accepting");
    std::vector<std::uint8_t> from_list(names.size(), 0);
    for (auto s : listed) from_list[s] = 1;
    for (std::uint32_t s = 0; s < names.size(); ++s)
      if (states[s].contains("accepting") && from_list[s] != acc[s])
        fail(source, "accepting",
             "disagrees with states[" + std::to_string(s) + "].accepting ('" + names[s] + "')");
    acc = from_list;
  }
  return game::make_turn_game(std::move(names), std::move(eve), std::move(acc), initial[0], edges);
}

game::TurnGame read_game_file(const std::string& path) {
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".tra") == 0)
    return read_prism_game(path);
  return parse_game_json(read_json_file(path, "game file"), path);
}

std::int64_t game_budget(const game::TurnGame& game, const GameSolveOptions& options) {
  synth::BudgetChoice choice;
  choice.budget = options.budget;
  // A budget wins; the factor is parsed only when it is used (as before the registry).
  if (!options.budget && !options.reg_factor.empty())
    choice.factor = synth::parse_reg_factor(options.reg_factor);
  return synth::admissible_budget(game, choice);
}

}  // namespace quasar::io
