// PRISM-games' explicit turn-based SMG files as a game (game_file.hpp, read_prism_game).
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "io/game_file.hpp"

namespace quasar::io {
namespace {

constexpr std::int64_t kMaxPrismWeight = std::int64_t(1) << 40;

struct Lines {
  std::string path;
  std::vector<std::string> text;  ///< line i + 1 of the file
};

Lines read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorKind::input, SourceLoc{path, 0, 0}, "cannot read the file");
  Lines l{path, {}};
  for (std::string s; std::getline(in, s);) {
    if (!s.empty() && s.back() == '\r') s.pop_back();
    l.text.push_back(s);
  }
  return l;
}

[[noreturn]] void fail(const Lines& f, std::size_t i, const std::string& what) {
  throw Error(ErrorKind::input, SourceLoc{f.path, int(i + 1), 1}, what);
}

bool skip(const std::string& s) {
  return s.empty() || s[0] == '#';
}

std::vector<std::string> fields(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

std::uint64_t number(const Lines& f, std::size_t i, const std::string& w, const char* what) {
  if (w.empty() || w.size() > 15 || w.find_first_not_of("0123456789") != std::string::npos)
    fail(f, i, std::string(what) + " '" + w + "' is not a non-negative integer");
  return std::stoull(w);
}

struct Choice {
  std::uint32_t src = 0, dst = 0;
  std::int64_t weight = 0;
};

}  // namespace

game::TurnGame read_prism_game(const std::string& tra_path) {
  const std::string stem = tra_path.substr(0, tra_path.size() - 4);  // without ".tra"
  const Lines tra = read_lines(tra_path);
  // Header "N:P C T" (states:players choices transitions), then "s:p c t prob [action]".
  std::size_t i = 0;
  while (i < tra.text.size() && skip(tra.text[i])) ++i;
  if (i == tra.text.size()) fail(tra, 0, "no header line \"states:players choices transitions\"");
  const auto head = fields(tra.text[i]);
  if (head.size() != 3 || head[0].find(':') == std::string::npos)
    fail(tra, i, "expected the turn-based SMG header \"states:players choices transitions\"");
  const std::uint64_t n = number(tra, i, head[0].substr(0, head[0].find(':')), "the state count");
  const std::uint64_t players = number(tra, i, head[0].substr(head[0].find(':') + 1), "players");
  if (players != 2)
    fail(tra, i, "a robot-against-human game has 2 players, not " + std::to_string(players));
  if (n == 0 || n > (std::uint64_t(1) << 30)) fail(tra, i, "the state count must be 1 .. 2^30");
  std::vector<int> owner(n, -1);
  std::map<std::pair<std::uint32_t, std::uint64_t>, std::size_t> choice_of;
  std::vector<Choice> choices;
  for (++i; i < tra.text.size(); ++i) {
    if (skip(tra.text[i])) continue;
    const auto w = fields(tra.text[i]);
    if (w.size() < 4 || w.size() > 5 || w[0].find(':') == std::string::npos)
      fail(tra, i, "expected \"state:player choice target probability [action]\"");
    const auto s = number(tra, i, w[0].substr(0, w[0].find(':')), "state");
    const auto p = number(tra, i, w[0].substr(w[0].find(':') + 1), "player");
    const auto c = number(tra, i, w[1], "choice"), t = number(tra, i, w[2], "target");
    if (s >= n || t >= n) fail(tra, i, "state out of range (" + std::to_string(n) + " states)");
    if (p > 1)
      fail(tra, i, "player " + std::to_string(p) + ": only players 0 (robot) and 1 (human)");
    if (owner[s] >= 0 && owner[s] != int(p)) fail(tra, i, "state " + w[0] + " changes owner");
    owner[s] = int(p);
    if (w[3] != "1" && w[3] != "1.0")
      fail(tra, i,
           "probability " + w[3] +
               ": only deterministic choices (probability 1) are a "
               "turn-based game");
    if (!choice_of.emplace(std::make_pair(std::uint32_t(s), c), choices.size()).second)
      fail(tra, i, "choice " + w[1] + " of state " + std::to_string(s) + " has several targets");
    choices.push_back({std::uint32_t(s), std::uint32_t(t), 0});
  }
  // Costs: "s c t r" per transition (FILE.trew, PRISM's -exporttransrewards layout).
  const std::string trew_path = stem + ".trew";
  if (!std::filesystem::exists(trew_path))
    throw Error(ErrorKind::input, SourceLoc{trew_path, 0, 0},
                "missing: the choices' costs (a transition-rewards file beside the .tra)");
  const Lines trew = read_lines(trew_path);
  bool header = false;
  for (std::size_t k = 0; k < trew.text.size(); ++k) {
    if (skip(trew.text[k])) continue;
    const auto w = fields(trew.text[k]);
    if (!header) {
      header = true;  // "states choices transitions-with-reward"
      continue;
    }
    if (w.size() != 4) fail(trew, k, "expected \"state choice target cost\"");
    const auto s = number(trew, k, w[0], "state"), c = number(trew, k, w[1], "choice");
    const auto it = choice_of.find({std::uint32_t(std::min<std::uint64_t>(s, UINT32_MAX)), c});
    if (it == choice_of.end()) fail(trew, k, "no such choice in " + tra.path);
    const auto r = number(trew, k, w[3], "cost");
    if (r > std::uint64_t(kMaxPrismWeight)) fail(trew, k, "cost exceeds 2^40");
    choices[it->second].weight = std::int64_t(r);
  }
  // Labels: "init" and the target label "goal" (FILE.lab: `0="init" 1="goal"`, "s: 0 1").
  const Lines lab = read_lines(stem + ".lab");
  std::map<std::string, std::string> index_of;  // label index -> name
  std::vector<std::uint8_t> init(n, 0), goal(n, 0);
  bool names = false;
  for (std::size_t k = 0; k < lab.text.size(); ++k) {
    if (skip(lab.text[k])) continue;
    const auto w = fields(lab.text[k]);
    if (!names) {
      names = true;
      for (const auto& d : w) {
        const auto eq = d.find('=');
        if (eq == std::string::npos || d.size() < eq + 3 || d[eq + 1] != '"' || d.back() != '"')
          fail(lab, k, "expected label declarations 0=\"init\" 1=\"goal\" ...");
        index_of[d.substr(0, eq)] = d.substr(eq + 2, d.size() - eq - 3);
      }
      continue;
    }
    if (w.empty() || w[0].back() != ':') fail(lab, k, "expected \"state: label ...\"");
    const auto s = number(lab, k, w[0].substr(0, w[0].size() - 1), "state");
    if (s >= n) fail(lab, k, "state out of range");
    for (std::size_t j = 1; j < w.size(); ++j) {
      const auto it = index_of.find(w[j]);
      if (it == index_of.end()) fail(lab, k, "undeclared label index " + w[j]);
      if (it->second == "init") init[s] = 1;
      if (it->second == "goal") goal[s] = 1;
    }
  }
  std::vector<std::uint32_t> inits;
  for (std::uint32_t s = 0; s < n; ++s)
    if (init[s]) inits.push_back(s);
  if (inits.size() != 1)
    throw Error(ErrorKind::input, SourceLoc{lab.path, 0, 0},
                "expected one state labelled \"init\", got " + std::to_string(inits.size()));
  std::vector<std::string> state_names;
  std::vector<std::uint8_t> eve(n);
  std::vector<game::TurnEdge> edges;
  for (std::uint32_t s = 0; s < n; ++s) {
    state_names.push_back("s" + std::to_string(s));
    eve[s] = owner[s] != 1;  // a state without choices: the robot's (a dead end or target)
  }
  for (const auto& c : choices) {
    // A choice without a reward line costs 0 (PRISM writes only the non-zero rewards).
    if (c.src == c.dst && goal[c.src]) continue;  // PRISM's self-loop on a goal state
    edges.push_back({c.src, c.dst, c.weight});
  }
  return game::make_turn_game(std::move(state_names), std::move(eve), std::move(goal), inits[0],
                              edges);
}

}  // namespace quasar::io
