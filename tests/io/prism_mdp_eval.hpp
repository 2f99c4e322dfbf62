// An independent reader and solver of the stochastic PRISM models `quasar export` writes
// (the `mdp` language form, with or without the energy variable e, and the explicit
// .tra/.trew/.lab files), for the tests. It shares no code with src/io/prism_stochastic.cpp
// or the engine: it parses the text (throwing std::runtime_error on anything outside the
// documented subset), then solves Rmin=? [ F "goal" ] (infinity where the goal is not
// reached with probability 1 under any strategy) and Pmax=? [ F "goal" ] by floating-point
// value iteration, as PRISM's default engines do.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace quasar_test::prism_mdp {

struct Choice {
  double cost = 0;
  std::vector<std::pair<std::size_t, double>> out;
};
struct Mdp {
  std::vector<std::vector<Choice>> choices;
  std::vector<bool> goal;
  std::size_t init = 0;
};

inline double fraction(const std::string& t) {
  const auto slash = t.find('/');
  if (slash == std::string::npos) return std::stod(t);
  return std::stod(t.substr(0, slash)) / std::stod(t.substr(slash + 1));
}

inline std::int64_t number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) throw std::runtime_error("missing '" + key + "' in: " + text);
  return std::stoll(text.substr(at + key.size()));
}

/// The language form. States are (s, e) with e = 0 when the model has no e.
inline Mdp parse_language(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::int64_t s_max = -1, e_max = 0, init = 0, goal_from = -1;
  bool seen_mdp = false, in_rewards = false;
  std::map<std::string, double> reward;
  struct Cmd {
    std::string label;
    std::int64_t s, e_max;
    std::vector<std::pair<std::int64_t, double>> out;  // s', p
    std::int64_t de;
  };
  std::vector<Cmd> cmds;
  while (std::getline(in, line)) {
    if (const auto c = line.find("//"); c != std::string::npos) line.resize(c);
    const auto b = line.find_first_not_of(' ');
    if (b == std::string::npos) continue;
    line = line.substr(b);
    if (line == "mdp") {
      seen_mdp = true;
    } else if (line.rfind("s : [0..", 0) == 0) {
      s_max = number_after(line, "..");
      init = number_after(line, "init ");
    } else if (line.rfind("e : [0..", 0) == 0) {
      e_max = number_after(line, "..");
      if (number_after(line, "init ") != 0) throw std::runtime_error("e starts at 0");
    } else if (line.rfind("label \"goal\" = s>=", 0) == 0) {
      goal_from = number_after(line, ">=");
    } else if (line.rfind("rewards \"cost\"", 0) == 0) {
      in_rewards = true;
    } else if (line == "endrewards") {
      in_rewards = false;
    } else if (in_rewards && line[0] == '[') {
      reward[line.substr(1, line.find(']') - 1)] = std::stod(line.substr(line.find(':') + 1));
    } else if (line[0] == '[') {
      Cmd c;
      c.label = line.substr(1, line.find(']') - 1);
      c.s = number_after(line, "] s=");
      const auto arrow = line.find("->");
      const std::string guard = line.substr(0, arrow);
      c.e_max = guard.find("e<=") != std::string::npos ? number_after(guard, "e<=") : -1;
      std::string rhs = line.substr(arrow + 2);
      if (rhs.empty() || rhs.back() != ';') throw std::runtime_error("no ';': " + line);
      rhs.pop_back();
      c.de = 0;
      std::istringstream parts(rhs);
      for (std::string part; std::getline(parts, part, '+');) {
        // " p:(s'=t)&(e'=e" then the next '+' piece holds "k)": rejoin those.
        if (part.find("(s'=") == std::string::npos) {
          c.de = std::stoll(part);
          continue;
        }
        const auto colon = part.find(':');
        c.out.emplace_back(number_after(part, "(s'="), fraction(part.substr(0, colon)));
      }
      cmds.push_back(c);
    } else if (line != "module game" && line != "endmodule") {
      throw std::runtime_error("unexpected line: " + line);
    }
  }
  if (!seen_mdp || s_max < 0 || goal_from < 0) throw std::runtime_error("not a quasar mdp");
  const std::size_t levels = std::size_t(e_max) + 1;
  Mdp m;
  const std::size_t n = std::size_t(s_max + 1) * levels;
  m.choices.resize(n);
  m.goal.resize(n);
  for (std::size_t i = 0; i < n; ++i) m.goal[i] = std::int64_t(i / levels) >= goal_from;
  m.init = std::size_t(init) * levels;
  for (const Cmd& c : cmds) {
    const double cost = reward.count(c.label) ? reward.at(c.label) : 0;
    for (std::int64_t e = 0; e <= e_max; ++e) {
      if (c.e_max >= 0 && e > c.e_max) continue;
      Choice ch;
      ch.cost = cost;
      for (const auto& [t, p] : c.out)
        ch.out.emplace_back(std::size_t(t) * levels + std::size_t(e + c.de), p);
      m.choices[std::size_t(c.s) * levels + std::size_t(e)].push_back(ch);
    }
  }
  return m;
}

/// The explicit form: .tra ("s c t p"), .trew ("s c t r"), .lab (init, goal = label 2).
inline Mdp parse_explicit(const std::string& tra, const std::string& trew, const std::string& lab) {
  Mdp m;
  std::istringstream t(tra);
  std::size_t n = 0, nc = 0, nt = 0;
  t >> n >> nc >> nt;
  m.choices.resize(n);
  m.goal.resize(n);
  for (std::size_t i = 0; i < nt; ++i) {
    std::size_t s = 0, c = 0, to = 0;
    double p = 0;
    if (!(t >> s >> c >> to >> p)) throw std::runtime_error(".tra: short");
    if (m.choices[s].size() <= c) m.choices[s].resize(c + 1);
    m.choices[s][c].out.emplace_back(to, p);
  }
  std::istringstream r(trew);
  std::size_t rn = 0, rc = 0, rt = 0;
  r >> rn >> rc >> rt;
  for (std::size_t i = 0; i < rt; ++i) {
    std::size_t s = 0, c = 0, to = 0;
    double v = 0;
    r >> s >> c >> to >> v;
    m.choices.at(s).at(c).cost = v;  // one cost per choice
  }
  std::istringstream l(lab);
  std::string line;
  std::getline(l, line);
  while (std::getline(l, line)) {
    const std::size_t s = std::stoul(line);
    std::istringstream ids(line.substr(line.find(':') + 1));
    for (int id; ids >> id;) {
      if (id == 0) m.init = s;
      if (id == 2) m.goal[s] = true;
    }
  }
  return m;
}

/// Pmax=? [ F "goal" ] per state.
inline std::vector<double> pmax(const Mdp& m) {
  std::vector<double> x(m.goal.size(), 0);
  for (std::size_t s = 0; s < x.size(); ++s) x[s] = m.goal[s] ? 1 : 0;
  for (int it = 0; it < 200000; ++it) {
    double change = 0;
    for (std::size_t s = 0; s < x.size(); ++s) {
      if (m.goal[s]) continue;
      double best = 0;
      for (const Choice& c : m.choices[s]) {
        double v = 0;
        for (const auto& [t, p] : c.out) v += p * x[t];
        best = std::max(best, v);
      }
      change = std::max(change, best - x[s]);
      x[s] = best;
    }
    if (change < 1e-14) break;
  }
  return x;
}

/// Rmin=? [ F "goal" ] at the initial state (infinity when no strategy finishes almost
/// surely): the states and choices that keep Pmax = 1 (greatest fixed point), then value
/// iteration of the least expected cost on them.
inline double rmin(const Mdp& m) {
  const std::size_t n = m.goal.size();
  std::vector<bool> keep(n, true);
  for (bool changed = true; changed;) {
    // reach: can reach goal using choices whose outcomes all stay in keep.
    std::vector<bool> reach(m.goal.begin(), m.goal.end());
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t s = 0; s < n; ++s) {
        if (reach[s] || !keep[s]) continue;
        for (const Choice& c : m.choices[s]) {
          bool stays = true, hits = false;
          for (const auto& [t, p] : c.out) {
            stays = stays && keep[t];
            hits = hits || reach[t];
          }
          if (stays && hits) {
            reach[s] = grew = true;
            break;
          }
        }
      }
    }
    changed = reach != keep;
    keep = reach;
  }
  if (!keep[m.init]) return std::numeric_limits<double>::infinity();
  std::vector<double> v(n, 0);
  for (int it = 0; it < 1000000; ++it) {
    double change = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (m.goal[s] || !keep[s]) continue;
      double best = std::numeric_limits<double>::infinity();
      for (const Choice& c : m.choices[s]) {
        double q = c.cost;
        bool stays = true;
        for (const auto& [t, p] : c.out) {
          stays = stays && keep[t];
          q += p * v[t];
        }
        if (stays) best = std::min(best, q);
      }
      change = std::max(change, std::abs(best - v[s]) / (1 + best));
      v[s] = best;
    }
    if (change < 1e-13) break;
  }
  return v[m.init];
}

}  // namespace quasar_test::prism_mdp
