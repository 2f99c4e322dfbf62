// An independent reader and solver of the PRISM-games models `quasar export` writes, for
// the tests (and the PRISM fuzzer). It shares no code with src/io/prism.cpp: it reads the
// text as PRISM's lexer would (a comment ends at '\n' or '\r'), accepts only the subset the
// exporter documents (docs/formats.md) and throws std::runtime_error on anything else, then
// solves <<robot>> R{"cost"}min=? [ F "goal" ] by value iteration from above on the game
// over (s, c): the robot minimises, the human maximises, "goal" states are worth 0.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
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

/// Hand-written matching (no std::regex: the fuzzer runs this a million times).
struct Cursor {
  const std::string& t;
  std::size_t i = 0;
  void spaces() {
    while (i < t.size() && (t[i] == ' ' || t[i] == '\t')) ++i;
  }
  bool lit(const std::string& s) {
    if (t.compare(i, s.size(), s) != 0) return false;
    i += s.size();
    return true;
  }
  bool number(std::int64_t& out) {
    const std::size_t b = i;
    out = 0;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9' && i - b < 18)
      out = out * 10 + (t[i++] - '0');
    return i > b && !(i < t.size() && t[i] >= '0' && t[i] <= '9');
  }
  bool word(std::string& out) {
    const std::size_t b = i;
    while (i < t.size() && (std::isalnum(static_cast<unsigned char>(t[i])) || t[i] == '_')) ++i;
    out = t.substr(b, i - b);
    return i > b;
  }
  bool var(std::string& out) {
    if (i < t.size() && (t[i] == 's' || t[i] == 'c')) {
      out = std::string(1, t[i++]);
      return true;
    }
    return false;
  }
  bool end() const { return i == t.size(); }
};

/// Splits on '&'.
inline std::vector<std::string> conjuncts(const std::string& g) {
  std::vector<std::string> out(1);
  for (char ch : g) {
    if (ch == '&')
      out.emplace_back();
    else
      out.back() += ch;
  }
  return out;
}

inline std::vector<Atom> parse_guard(const std::string& g, std::size_t line) {
  std::vector<Atom> out;
  for (const auto& part : conjuncts(g)) {
    Cursor c{part};
    Atom a;
    c.spaces();
    if (!c.var(a.var)) fail(line, "unsupported guard", g);
    c.spaces();
    a.at_least = c.lit(">=");
    if (!a.at_least && !c.lit("=")) fail(line, "unsupported guard", g);
    c.spaces();
    if (!c.number(a.n)) fail(line, "unsupported guard", g);
    c.spaces();
    if (!c.end()) fail(line, "unsupported guard", g);
    out.push_back(a);
  }
  return out;
}

/// "[label]" at the cursor.
inline bool bracketed(Cursor& c, std::string& label) {
  return c.lit("[") && c.word(label) && c.lit("]");
}

inline std::map<std::string, std::int64_t> parse_update(const std::string& u, std::size_t line) {
  std::map<std::string, std::int64_t> out;
  if (u == "true") return out;
  for (const auto& part : conjuncts(u)) {
    Cursor c{part};
    std::string v;
    std::int64_t n = 0;
    c.spaces();
    if (!(c.lit("(") && c.var(v) && c.lit("'=") && c.number(n) && c.lit(")")))
      fail(line, "unsupported update", u);
    c.spaces();
    if (!c.end()) fail(line, "unsupported update", u);
    if (!out.emplace(v, n).second) fail(line, "updated twice", u);
  }
  return out;
}

inline Model parse(const std::string& text) {
  Model m;
  enum { top, player, module, rewards } where = top;
  std::string who;
  bool seen_smg = false, seen_goal = false, seen_module = false;
  std::set<std::string> decls;
  const auto lines = prism_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    Cursor c{l};
    std::string label, v;
    std::int64_t a = 0, b = 0;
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
      } else if (!seen_goal && c.lit("label \"goal\" = s>=") && c.number(a) && c.lit(";") &&
                 c.end()) {
        m.goal_from = a;
        seen_goal = true;
      } else {
        fail(i, "unsupported line", l);
      }
    } else if (where == player) {
      if (l == "endplayer") {
        where = top;
        continue;
      }
      while (true) {
        c.spaces();
        if (!bracketed(c, label)) fail(i, "bad player label", l);
        if (!m.owner.emplace(label, who).second) fail(i, "label owned twice", label);
        if (c.end()) break;
        if (!c.lit(",")) fail(i, "bad player list", l);
      }
    } else if (where == module) {
      if (l == "endmodule") {
        where = top;
      } else if (c.var(v) && c.lit(" : [0..") && c.number(a) && c.lit("] init ") && c.number(b) &&
                 c.lit(";") && c.end()) {
        if (!decls.insert(v).second) fail(i, "variable declared twice", l);
        (v == "s" ? m.s_max : m.c_max) = a;
        (v == "s" ? m.s_init : m.c_init) = b;
      } else if (Cursor d{l}; bracketed(d, label) && d.lit(" ")) {
        const std::size_t arrow = l.find(" -> ", d.i);
        if (arrow == std::string::npos || l.back() != ';') fail(i, "unsupported command", l);
        Command cmd{label, parse_guard(l.substr(d.i, arrow - d.i), i), {}, i};
        cmd.update = parse_update(l.substr(arrow + 4, l.size() - arrow - 5), i);
        m.commands.push_back(std::move(cmd));
      } else {
        fail(i, "unsupported module line", l);
      }
    } else {
      if (l == "endrewards") {
        where = top;
      } else if (bracketed(c, label) && c.lit(" true : ") && c.number(a) && c.lit(";") && c.end()) {
        if (!m.reward.emplace(label, a).second) fail(i, "reward given twice", l);
      } else {
        fail(i, "unsupported rewards line", l);
      }
    }
  }
  if (!seen_smg || !seen_module || !seen_goal || decls.size() != 2 || where != top)
    throw std::runtime_error("incomplete model");
  for (const auto& cmd : m.commands)
    if (!m.owner.count(cmd.label)) fail(cmd.line, "label of no player", cmd.label);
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
  for (const auto& cmd : m.commands) {
    // The guard's box (v = n or v >= n per variable), then `holds` on each state of it.
    std::int64_t lo[2] = {0, 0}, hi[2] = {m.s_max, m.c_max};
    for (const auto& a : cmd.guard) {
      const int k = a.var == "s" ? 0 : 1;
      lo[k] = std::max(lo[k], a.n);
      if (!a.at_least) hi[k] = std::min(hi[k], a.n);
    }
    for (std::int64_t si = lo[0]; si <= hi[0]; ++si)
      for (std::int64_t ci = lo[1]; ci <= hi[1]; ++ci) {
        const auto s = std::size_t(si), c = std::size_t(ci);
        if (!holds(cmd.guard, si, ci)) continue;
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
