// Test fixture: (1) a hand-built pddl::Task equal to what the translator should make of
// domains/franka-hri.pddl (and its alternating variant) on a reference problem, and (2) an
// independent, direct implementation of the reference game's rules
// (REFERENCE-SEMANTICS.md §2.2, §2.3, §2.6) that counts reachable states and edges.
// Agreement of (1)+explore() with (2) checks the domain's derivation; (2) against the
// reference's numbers checks the reading of the rules.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "pddl/task.hpp"

namespace quasar::game::testing {

struct FrankaProblem {
  std::vector<std::string> robot_locs;    // box_loc \ hbox_loc
  std::vector<std::string> human_locs;    // hbox_loc
  std::string robot_init;                 // "else" or a location: (ready robot_init)
  std::vector<std::string> box_init;      // per box b<i>: location or "else"
  std::vector<std::string> support, top;  // arch experiments (§2.3 rule 4)

  std::vector<std::string> locs() const {  // L in problem order: robot region first
    std::vector<std::string> l = robot_locs;
    l.insert(l.end(), human_locs.begin(), human_locs.end());
    return l;
  }
  bool is_human(const std::string& l) const {
    return std::find(human_locs.begin(), human_locs.end(), l) != human_locs.end();
  }
  bool is_robot_region(const std::string& l) const {
    return std::find(robot_locs.begin(), robot_locs.end(), l) != robot_locs.end();
  }
};

// §3 cost of a robot action given its reference location (empty = none -> 1).
inline std::int64_t ref_cost(const FrankaProblem& p, const std::string& ref, std::int64_t f) {
  return p.is_robot_region(ref) ? f : 1;
}
inline std::int64_t transit_cost(const FrankaProblem& p, const std::string& l1,
                                 const std::string& l2, std::int64_t f) {
  if (l2 != "else") return ref_cost(p, l2, f);
  if (l1 != "else") return ref_cost(p, l1, f);  // the else quirk: priced by the source
  return 1;
}

// The task the translator should produce for domains/franka-hri.pddl (alternating = the
// bounded variant: human-move additionally requires "robot not heading to this box" and has
// no conditional effect). Variable 0: robot configuration; variable 1+i: location of b<i>.
inline pddl::Task franka_task(const FrankaProblem& p, std::int64_t f, bool alternating = false) {
  pddl::Task t;
  t.domain_name = alternating ? "franka-hri-alternating" : "franka-hri";
  const std::vector<std::string> L = p.locs();
  std::vector<std::string> G = {"else"};
  G.insert(G.end(), L.begin(), L.end());
  const std::uint32_t nb = static_cast<std::uint32_t>(p.box_init.size());
  auto box = [](std::uint32_t i) { return "b" + std::to_string(i); };

  auto add_atom = [&](const std::string& pred, std::vector<std::string> args, std::uint32_t var,
                      pddl::Variable& v) {
    std::uint32_t id = static_cast<std::uint32_t>(t.atoms.size());
    t.atoms.push_back({pred, args});
    t.atom_var.push_back(var);
    t.atom_value.push_back(static_cast<std::uint32_t>(v.values.size()));
    std::string s = pred + "(";
    for (std::size_t k = 0; k < args.size(); ++k) s += (k ? "," : "") + args[k];
    v.values.push_back(s + ")");
    v.atom.push_back(static_cast<std::int32_t>(id));
  };
  pddl::Variable robot{"robot", {}, {}};
  for (const auto& g : G) add_atom("ready", {g}, 0, robot);
  for (const auto& g : G) add_atom("holding", {g}, 0, robot);
  for (std::uint32_t b = 0; b < nb; ++b) add_atom("to-obj", {box(b)}, 0, robot);
  t.variables.push_back(robot);
  std::vector<std::string> box_vals = L;
  box_vals.push_back("else");
  box_vals.push_back("ee");
  for (std::uint32_t b = 0; b < nb; ++b) {
    pddl::Variable v{box(b), {}, {}};
    for (const auto& x : box_vals) add_atom("on", {box(b), x}, b + 1, v);
    t.variables.push_back(v);
  }
  auto idx = [](const std::vector<std::string>& xs, const std::string& x) {
    return static_cast<std::uint32_t>(std::find(xs.begin(), xs.end(), x) - xs.begin());
  };
  const std::uint32_t nG = static_cast<std::uint32_t>(G.size());
  auto ready = [&](const std::string& g) { return idx(G, g); };
  auto holding = [&](const std::string& g) { return nG + idx(G, g); };
  auto to_obj = [&](std::uint32_t b) { return 2 * nG + b; };
  auto at = [&](const std::string& x) { return idx(box_vals, x); };
  auto pos = [](std::uint32_t var, std::uint32_t val) { return pddl::Literal{var, val, true}; };
  auto neg = [](std::uint32_t var, std::uint32_t val) { return pddl::Literal{var, val, false}; };
  auto free_lits = [&](const std::string& l) {  // forall x: not on(x, l)
    std::vector<pddl::Literal> out;
    for (std::uint32_t x = 0; x < nb; ++x) out.push_back(neg(x + 1, at(l)));
    return out;
  };
  auto add_op = [&](std::string name, std::vector<std::string> args, std::vector<pddl::Literal> pre,
                    std::vector<pddl::Effect> eff, std::int64_t cost) {
    pddl::Operator o;
    o.name = std::move(name);
    o.args = std::move(args);
    o.precondition = std::move(pre);
    o.effects = std::move(eff);
    o.cost = cost;
    t.operators.push_back(std::move(o));
  };
  for (std::uint32_t b = 0; b < nb; ++b)
    for (const auto& l1 : G)
      for (const auto& l2 : G)
        add_op("transit", {box(b), l1, l2}, {pos(0, ready(l1)), pos(b + 1, at(l2))},
               {{{}, 0, to_obj(b)}}, transit_cost(p, l1, l2, f));
  for (std::uint32_t b = 0; b < nb; ++b)
    for (const auto& l : G)
      add_op("grasp", {box(b), l}, {pos(0, to_obj(b)), pos(b + 1, at(l))},
             {{{}, 0, holding(l)}, {{}, b + 1, at("ee")}}, l == "else" ? 1 : ref_cost(p, l, f));
  for (std::uint32_t b = 0; b < nb; ++b)
    for (const auto& l1 : G)
      for (const auto& l2 : L) {
        if (l1 == l2) continue;
        auto pre = free_lits(l2);
        pre.insert(pre.begin(), {pos(0, holding(l1)), pos(b + 1, at("ee"))});
        add_op("transfer", {box(b), l1, l2}, pre, {{{}, 0, holding(l2)}}, ref_cost(p, l2, f));
      }
  for (std::uint32_t b = 0; b < nb; ++b)
    for (const auto& l : L) {
      auto pre = free_lits(l);
      pre.insert(pre.begin(), {pos(0, holding(l)), pos(b + 1, at("ee"))});
      add_op("release", {box(b), l}, pre, {{{}, 0, ready(l)}, {{}, b + 1, at(l)}},
             ref_cost(p, l, f));
    }
  auto in = [](const std::vector<std::string>& xs, const std::string& x) {
    return std::find(xs.begin(), xs.end(), x) != xs.end();
  };
  for (std::uint32_t b = 0; b < nb; ++b)
    for (const auto& l1 : p.human_locs)
      for (const auto& l2 : p.human_locs) {
        if (l1 == l2 || in(p.top, l2)) continue;
        auto pre = free_lits(l2);
        pre.insert(pre.begin(), pos(b + 1, at(l1)));
        if (in(p.support, l1))
          for (const auto& tl : p.top)
            for (std::uint32_t x = 0; x < nb; ++x) pre.push_back(neg(x + 1, at(tl)));
        std::vector<pddl::Effect> eff = {{{}, b + 1, at(l2)}};
        if (alternating)
          pre.push_back(neg(0, to_obj(b)));
        else
          eff.push_back({{pos(0, to_obj(b))}, 0, ready(l1)});
        add_op("human-move", {box(b), l1, l2}, pre, eff, 0);
      }
  t.initial.push_back(ready(p.robot_init));
  for (std::uint32_t b = 0; b < nb; ++b) t.initial.push_back(at(p.box_init[b]));
  return t;
}

// ---- direct implementation of the reference rules ------------------------------------

struct RefCounts {
  std::uint64_t states = 0, edges = 0;
};

// Reactive game (§2.2, §2.3) or, with bound >= 0, the alternating bounded game (§2.6).
inline RefCounts reference_counts(const FrankaProblem& p, int alternating_bound = -1) {
  const std::vector<std::string> L = p.locs();
  const int nb = static_cast<int>(p.box_init.size());
  // Robot config: kind 0 ready(loc), 1 holding(loc), 2 to-obj(box); locs as strings.
  struct S {
    int kind;
    std::string arg;  // loc, or box index as string
    std::vector<std::string> box;
    int k;
    bool operator<(const S& o) const {
      return std::tie(kind, arg, box, k) < std::tie(o.kind, o.arg, o.box, o.k);
    }
  };
  auto in = [](const std::vector<std::string>& xs, const std::string& x) {
    return std::find(xs.begin(), xs.end(), x) != xs.end();
  };
  auto occupied_by_other = [&](const S& s, const std::string& l, int b) {
    for (int x = 0; x < nb; ++x)
      if (x != b && s.box[x] == l) return true;
    return false;
  };
  struct Act {
    std::string name;
    int b;
    std::string l1, l2;
  };
  std::vector<std::string> G = {"else"};
  G.insert(G.end(), L.begin(), L.end());
  auto robot_actions = [&](const S& s) {
    std::vector<std::pair<Act, S>> out;
    for (int b = 0; b < nb; ++b) {
      if (s.kind == 0)  // transit b l1 l2: ready l1, on b l2 (l2 in G)
        if (in(G, s.box[b])) {
          S t = s;
          t.kind = 2;
          t.arg = std::to_string(b);
          out.push_back({{"transit", b, s.arg, s.box[b]}, t});
        }
      if (s.kind == 2 && s.arg == std::to_string(b) && in(G, s.box[b])) {
        S t = s;
        t.kind = 1;
        t.arg = s.box[b];
        t.box[b] = "ee";
        out.push_back({{"grasp", b, s.box[b], ""}, t});
      }
      if (s.kind == 1 && s.box[b] == "ee") {
        for (const auto& l2 : L) {
          if (l2 == s.arg || occupied_by_other(s, l2, b)) continue;
          S t = s;
          t.arg = l2;
          out.push_back({{"transfer", b, s.arg, l2}, t});
        }
        if (in(L, s.arg) && !occupied_by_other(s, s.arg, b)) {
          S t = s;
          t.kind = 0;
          t.box[b] = s.arg;
          out.push_back({{"release", b, s.arg, ""}, t});
        }
      }
    }
    return out;
  };
  // Valid human moves (b, l1, l2); `a` null in the alternating step.
  auto human_moves = [&](const S& s, const Act* a) {
    std::vector<std::tuple<int, std::string, std::string>> out;
    for (int b = 0; b < nb; ++b)
      for (const auto& l1 : p.human_locs)
        for (const auto& l2 : p.human_locs) {
          if (l1 == l2 || s.box[b] != l1) continue;  // rule 1
          if (s.kind == 2) {                         // rule 2
            if (s.arg == std::to_string(b)) continue;
          } else if (a && a->name == "release" && a->l1 == l2) {
            continue;
          }
          if (occupied_by_other(s, l2, b)) continue;  // rule 3
          if (in(p.top, l2)) continue;                // rule 4
          if (in(p.support, l1)) {
            bool blocked = false;
            for (int x = 0; x < nb; ++x)
              if (x != b && in(p.top, s.box[x])) blocked = true;
            if (a && a->name == "release" && in(p.top, a->l1)) blocked = true;
            if (blocked) continue;
          }
          out.emplace_back(b, l1, l2);
        }
    return out;
  };
  S init{0, p.robot_init, p.box_init, std::max(alternating_bound, 0)};
  std::set<S> seen{init};
  std::deque<S> queue{init};
  RefCounts rc;
  while (!queue.empty()) {
    S s = queue.front();
    queue.pop_front();
    ++rc.states;
    auto push = [&](const S& t) {
      if (seen.insert(t).second) queue.push_back(t);
    };
    auto acts = robot_actions(s);
    if (alternating_bound >= 0) {
      auto hm = s.k > 0 ? human_moves(s, nullptr) : decltype(human_moves(s, nullptr)){};
      // The reference counts one edge per robot action and one per human move (§2.6).
      for (auto& [a, t] : acts) {
        ++rc.edges;
        push(t);
      }
      if (!acts.empty()) rc.edges += hm.size();
      for (auto& [b, l1, l2] : hm) {
        S t = s;
        t.box[b] = l2;
        --t.k;
        push(t);
      }
      continue;
    }
    for (auto& [a, t] : acts) {
      ++rc.edges;
      push(t);
      for (auto& [b, l1, l2] : human_moves(s, &a)) {
        ++rc.edges;
        S u = t;
        u.box[b] = l2;
        if (a.name == "transit" && a.b == b && a.l2 == l1) {  // §2.3 special case
          u.kind = 0;
          u.arg = l1;
        }
        push(u);
      }
    }
  }
  return rc;
}

// The reference problems (REFERENCE-SEMANTICS.md §8), as FrankaProblem values.
inline FrankaProblem quantitative_problem() {
  return {{"l0", "l1"}, {"l6", "l7"}, "l0", {"else", "l7"}, {}, {}};
}
inline FrankaProblem arch1_problem() {
  return {{"l0", "l1", "l2"}, {"l6", "l7"}, "l0", {"else", "else", "else"}, {"l0", "l1"}, {"l2"}};
}
inline FrankaProblem arch2_problem() {
  // hbox_loc l0 l1 l2 l7, box_loc l6.
  return {{"l6"}, {"l0", "l1", "l2", "l7"}, "l0", {"else", "else", "else"}, {"l0", "l1"}, {"l2"}};
}
inline FrankaProblem bounded_problem() {
  return {{}, {"l0", "l1", "l6", "l7"}, "l0", {"else", "l7"}, {}, {}};
}
inline FrankaProblem bounded_arch_problem() {
  return {{}, {"l0", "l1", "l2", "l6", "l7"}, "l0", {"else", "else", "else"}, {"l0", "l1"}, {"l2"}};
}
inline FrankaProblem regret_problem() {
  return {{"l0", "l1"}, {"l6", "l7", "l8"}, "else", {"l0", "l6"}, {}, {}};
}
inline FrankaProblem regret_problem_1() {
  return {{"l0", "l1"}, {"l6", "l7"}, "else", {"l0", "l6"}, {}, {}};
}
inline FrankaProblem iros_boxes_p00() {
  return {{"l0", "l1", "l2", "l3"}, {"l6", "l7", "l8", "l9"}, "else", {"l0", "l6"}, {}, {}};
}

}  // namespace quasar::game::testing
