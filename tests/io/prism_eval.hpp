// An independent reader and solver of the PRISM-games models `quasar export` writes, for
// the tests (and the PRISM fuzzer). It shares no code with src/io/prism.cpp: it reads the
// text as PRISM's lexer would (a comment ends at '\n' or '\r'), accepts only the subset the
// exporter documents (docs/formats.md) and throws std::runtime_error on anything else, then
// solves <<robot>> R{"cost"}min=? [ F "goal" ] by value iteration from above on the game
// over (s, c): the robot minimises, the human maximises, "goal" states are worth 0.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace quasar_test::prism {

inline constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max();

struct Atom {
  std::string var;  // "s" or "c"
  bool at_least;    // v >= n, else v = n
  std::int64_t n;
};

struct Command {
  std::string label;
  std::vector<Atom> guard;
  std::map<std::string, std::int64_t> update;  // empty: "true" (a self-loop)
  std::size_t line;
};

struct Model {
  std::map<std::string, std::string> owner;  // label -> player
  std::int64_t s_max = 0, s_init = 0, c_max = 0, c_init = 0;
  std::vector<Command> commands;
  std::int64_t goal_from = 0;                  // label "goal" = s>=goal_from
  std::map<std::string, std::int64_t> reward;  // rewards "cost"
};

/// Lines as PRISM's lexer sees them: "\n", "\r" and "\r\n" end a line (and a comment).
inline std::vector<std::string> prism_lines(const std::string& text) {
  std::vector<std::string> out(1);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '\r' || ch == '\n') {
      if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  for (auto& l : out) {
    if (const auto at = l.find("//"); at != std::string::npos) l.resize(at);
    const auto b = l.find_first_not_of(" \t"), e = l.find_last_not_of(" \t");
    l = b == std::string::npos ? std::string() : l.substr(b, e - b + 1);
  }
  return out;
}

[[noreturn]] inline void fail(std::size_t line, const std::string& why, const std::string& text) {
  throw std::runtime_error("line " + std::to_string(line + 1) + ": " + why + ": '" + text + "'");
}

inline std::vector<Atom> parse_guard(const std::string& g, std::size_t line) {
  static const std::regex atom(R"(^\s*(s|c)\s*(=|>=)\s*(\d+)\s*$)");
  std::vector<Atom> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t amp = g.find('&', start);
    const std::string part = g.substr(start, amp == std::string::npos ? amp : amp - start);
    std::smatch m;
    if (!std::regex_match(part, m, atom)) fail(line, "unsupported guard", g);
    out.push_back({m[1], m[2] == ">=", std::stoll(m[3])});
    if (amp == std::string::npos) return out;
    start = amp + 1;
  }
}

inline Model parse(const std::string& text) {
  static const std::regex decl(R"(^(s|c) : \[0\.\.(\d+)\] init (\d+);$)");
  static const std::regex cmd(R"(^\[(\w+)\] (.+) -> (.+);$)");
  static const std::regex upd(R"(^\s*\((s|c)'=(\d+)\)\s*$)");
  static const std::regex rew(R"(^\[(\w+)\] true : (\d+);$)");
  static const std::regex goal(R"(^label "goal" = s>=(\d+);$)");
  static const std::regex player_label(R"(^\[(\w+)\]$)");
  Model m;
  enum { top, player, module, rewards } where = top;
  std::string who;
  bool seen_smg = false, seen_goal = false, seen_module = false;
  std::set<std::string> decls;
  const auto lines = prism_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    std::smatch x;
    if (l.empty()) continue;
    if (where == top) {
      if (l == "smg" && !seen_smg) {
        seen_smg = true;
      } else if (l.rfind("player ", 0) == 0 && seen_smg) {
        who = l.substr(7);
        where = player;
      } else if (l == "module game" && !seen_module) {
        where = module;
        seen_module = true;
      } else if (l == "rewards \"cost\"") {
        where = rewards;
      } else if (std::regex_match(l, x, goal) && !seen_goal) {
        m.goal_from = std::stoll(x[1]);
        seen_goal = true;
      } else {
        fail(i, "unsupported line", l);
      }
    } else if (where == player) {
      if (l == "endplayer") {
        where = top;
        continue;
      }
      std::size_t start = 0;
      while (start < l.size()) {
        std::size_t comma = l.find(',', start);
        std::string item = l.substr(start, comma == std::string::npos ? comma : comma - start);
        item.erase(0, item.find_first_not_of(' '));
        if (!std::regex_match(item, x, player_label)) fail(i, "bad player label", item);
        if (!m.owner.emplace(x[1], who).second) fail(i, "label owned twice", x[1]);
        start = comma == std::string::npos ? l.size() : comma + 1;
      }
    } else if (where == module) {
      if (l == "endmodule") {
        where = top;
      } else if (std::regex_match(l, x, decl)) {
        if (!decls.insert(x[1]).second) fail(i, "variable declared twice", l);
        (x[1] == "s" ? m.s_max : m.c_max) = std::stoll(x[2]);
        (x[1] == "s" ? m.s_init : m.c_init) = std::stoll(x[3]);
      } else if (std::regex_match(l, x, cmd)) {
        Command c{x[1], parse_guard(x[2], i), {}, i};
        const std::string u = x[3];
        if (u != "true") {
          std::size_t start = 0;
          while (true) {
            const std::size_t amp = u.find('&', start);
            const std::string part = u.substr(start, amp == std::string::npos ? amp : amp - start);
            std::smatch y;
            if (!std::regex_match(part, y, upd)) fail(i, "unsupported update", u);
            if (!c.update.emplace(y[1], std::stoll(y[2])).second) fail(i, "updated twice", u);
            if (amp == std::string::npos) break;
            start = amp + 1;
          }
        }
        m.commands.push_back(std::move(c));
      } else {
        fail(i, "unsupported module line", l);
      }
    } else {
      if (l == "endrewards") {
        where = top;
      } else if (std::regex_match(l, x, rew)) {
        if (!m.reward.emplace(x[1], std::stoll(x[2])).second) fail(i, "reward given twice", l);
      } else {
        fail(i, "unsupported rewards line", l);
      }
    }
  }
  if (!seen_smg || !seen_module || !seen_goal || decls.size() != 2 || where != top)
    throw std::runtime_error("incomplete model");
  for (const auto& c : m.commands)
    if (!m.owner.count(c.label)) fail(c.line, "label of no player", c.label);
  for (const auto& [l, _] : m.reward)
    if (!m.owner.count(l)) throw std::runtime_error("reward on an unknown label " + l);
  return m;
}

/// The solved game: value[s][c] (kInf: the robot cannot force "goal").
struct Solved {
  std::vector<std::vector<std::int64_t>> value;
};

inline bool holds(const std::vector<Atom>& g, std::int64_t s, std::int64_t c) {
  for (const auto& a : g) {
    const std::int64_t v = a.var == "s" ? s : c;
    if (a.at_least ? v < a.n : v != a.n) return false;
  }
  return true;
}

/// Value iteration from above (every non-goal state starts at infinity and only decreases;
/// integer rewards make it stop). Throws if a state has commands of both players, an update
/// leaves a variable's range, or the human has a reward.
inline Solved solve(const Model& m) {
  const std::size_t S = std::size_t(m.s_max) + 1, C = std::size_t(m.c_max) + 1;
  struct Move {
    std::int64_t reward, s, c;
  };
  std::vector<std::vector<std::vector<Move>>> moves(S, std::vector<std::vector<Move>>(C));
  std::vector<std::vector<int>> owner(S, std::vector<int>(C, -1));  // 0 robot, 1 human
  for (std::size_t s = 0; s < S; ++s)
    for (std::size_t c = 0; c < C; ++c)
      for (const auto& cmd : m.commands) {
        if (!holds(cmd.guard, std::int64_t(s), std::int64_t(c))) continue;
        const int who = m.owner.at(cmd.label) == "robot" ? 0 : 1;
        if (owner[s][c] >= 0 && owner[s][c] != who)
          throw std::runtime_error("state (" + std::to_string(s) + "," + std::to_string(c) +
                                   ") has commands of both players");
        owner[s][c] = who;
        const auto r = m.reward.find(cmd.label);
        const std::int64_t rw = r == m.reward.end() ? 0 : r->second;
        if (who == 1 && rw != 0) throw std::runtime_error("a human label has a reward");
        const std::int64_t ns = cmd.update.count("s") ? cmd.update.at("s") : std::int64_t(s);
        const std::int64_t nc = cmd.update.count("c") ? cmd.update.at("c") : std::int64_t(c);
        if (ns < 0 || ns > m.s_max || nc < 0 || nc > m.c_max)
          throw std::runtime_error("update out of range at line " + std::to_string(cmd.line));
        moves[s][c].push_back({rw, ns, nc});
      }
  Solved out;
  out.value.assign(S, std::vector<std::int64_t>(C, kInf));
  for (std::size_t s = std::size_t(m.goal_from); s < S; ++s) out.value[s].assign(C, 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t s = 0; s < std::size_t(m.goal_from) && s < S; ++s)
      for (std::size_t c = 0; c < C; ++c) {
        if (moves[s][c].empty()) continue;  // a deadlock never reaches the goal
        std::int64_t best = owner[s][c] == 0 ? kInf : 0;
        for (const auto& mv : moves[s][c]) {
          const std::int64_t v = out.value[mv.s][mv.c];
          const std::int64_t total = v == kInf ? kInf : v + mv.reward;
          best = owner[s][c] == 0 ? std::min(best, total) : std::max(best, total);
        }
        if (best < out.value[s][c]) {
          out.value[s][c] = best;
          changed = true;
        }
      }
  }
  return out;
}

}  // namespace quasar_test::prism
