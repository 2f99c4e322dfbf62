// Independent checker of permissive strategies (admissible_check.hpp).
#include "synth/admissible_check.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <tuple>

#include "common/error.hpp"

namespace quasar::synth {
namespace {

using game::TurnGame;

/// One value table over (v, k <= B), computed layer by layer from the most expensive.
class LayeredTable {
 public:
  /// `adversarial`: the human maximises. `robot_may(v, k)`: may a robot move enter (v, k),
  /// may a play be at (v, k) (false: a loss there).
  LayeredTable(const TurnGame& g, std::int64_t b, bool adversarial,
               const std::function<bool(std::uint32_t, std::int64_t)>& robot_may,
               const Deadline& deadline)
      : g_(g), b_(b), t_(std::size_t(b + 1) * g.num_states(), b + 1) {
    for (std::int64_t k = b; k >= 0; --k) {
      deadline.check("admissible checker");
      for (bool changed = true; changed;) {
        changed = false;
        for (std::uint32_t v = 0; v < g.num_states(); ++v) {
          const std::int64_t x = step(v, k, adversarial, robot_may);
          if (x < at(v, k)) t_[index(v, k)] = x, changed = true;
        }
      }
    }
  }
  std::int64_t at(std::uint32_t v, std::int64_t k) const {
    return k > b_ ? b_ + 1 : t_[index(v, k)];
  }

 private:
  std::size_t index(std::uint32_t v, std::int64_t k) const {
    return std::size_t(k) * g_.num_states() + v;
  }
  std::int64_t step(std::uint32_t v, std::int64_t k, bool adversarial,
                    const std::function<bool(std::uint32_t, std::int64_t)>& robot_may) const {
    if (!robot_may(v, k)) return b_ + 1;
    if (g_.target(v)) return k;
    const std::uint32_t e0 = g_.edge_begin[v], e1 = g_.edge_begin[v + 1];
    if (e0 == e1) return b_ + 1;
    const bool minimise = g_.eve[v] || !adversarial;
    std::int64_t out = minimise ? b_ + 1 : 0;
    for (std::uint32_t e = e0; e < e1; ++e) {
      const std::int64_t w = g_.edge_weight[e];
      const std::int64_t k2 = w > b_ - k ? b_ + 1 : k + w;
      std::int64_t x = at(g_.edge_dst[e], k2);
      if (g_.eve[v] && k2 <= b_ && !robot_may(g_.edge_dst[e], k2)) x = b_ + 1;
      out = minimise ? std::min(out, x) : std::max(out, x);
    }
    return out;
  }
  const TurnGame& g_;
  std::int64_t b_;
  std::vector<std::int64_t> t_;
};

using Key = std::tuple<std::uint32_t, std::int64_t, std::int64_t, bool>;
Key key(const AdmissiblePosition& p) {
  return {p.state, p.cost, p.lock ? 0 : p.promise, p.lock};
}

class Checker {
 public:
  Checker(const TurnGame& g, AdmissibleObjective o, std::int64_t b, bool qual, const Deadline& d)
      : g_(g),
        o_(o),
        b_(b),
        qual_(qual),
        d_(d),
        a_(
            g, b, true, [](std::uint32_t, std::int64_t) { return true; }, d),
        c_(g, b, false, coop_region(), d) {}

  std::string check(const PermissiveStrategy& s) {
    if (o_ == AdmissibleObjective::admissible_winning && a_.at(g_.initial, 0) > b_)
      return s.positions.empty() ? ""
                                 : "no strategy wins within the budget, yet positions are given";
    if (s.positions.empty() || s.moves.size() != s.positions.size()) return "no positions";
    if (key(s.positions[0]) != Key{g_.initial, 0, b_ + 2, false})
      return "position 0 is not the initial position";
    std::map<Key, std::uint32_t> index;
    for (std::uint32_t i = 0; i < s.positions.size(); ++i)
      if (!index.emplace(key(s.positions[i]), i).second)
        return "duplicate position " + std::to_string(i);
    for (std::uint32_t i = 0; i < s.positions.size(); ++i) {
      const auto expected = moves_of(s.positions[i]);
      std::map<std::uint32_t, std::set<Key>> given;
      for (const auto& m : s.moves[i]) {
        if (m.edge >= g_.num_edges() || m.edge < g_.edge_begin[s.positions[i].state] ||
            m.edge >= g_.edge_begin[s.positions[i].state + 1])
          return where(s.positions[i]) + ": a move that is not an edge of the state";
        auto& set = given[m.edge];
        for (auto n : m.successors) {
          if (n >= s.positions.size()) return where(s.positions[i]) + ": successor out of range";
          set.insert(key(s.positions[n]));
        }
      }
      for (const auto& [e, succ] : given)
        if (!expected.count(e))
          return where(s.positions[i]) + ": allows the move to " + g_.names[g_.edge_dst[e]] +
                 ", which no admissible strategy takes there";
      for (const auto& [e, succ] : expected) {
        if (!given.count(e))
          return where(s.positions[i]) + ": misses the move to " + g_.names[g_.edge_dst[e]];
        if (given[e] != succ)
          return where(s.positions[i]) + ": wrong successor positions for the move to " +
                 g_.names[g_.edge_dst[e]];
      }
      d_.check("admissible checker");
    }
    return "";
  }

 private:
  std::function<bool(std::uint32_t, std::int64_t)> coop_region() const {
    if (o_ != AdmissibleObjective::admissible_winning)
      return [](std::uint32_t, std::int64_t) { return true; };
    return [this](std::uint32_t v, std::int64_t k) { return a_.at(v, k) <= b_; };
  }
  std::string where(const AdmissiblePosition& p) const {
    return "position (" + g_.names[p.state] + ", cost " + std::to_string(p.cost) + ")";
  }
  /// acVal = aVal at (v, k): no strategy guaranteeing aVal finishes cheaper with help.
  bool exact(std::uint32_t v, std::int64_t k) {
    const std::int64_t s = a_.at(v, k);
    if (s > b_) return c_.at(v, k) > b_;
    auto it = restricted_.find(s);
    if (it == restricted_.end())
      it = restricted_
               .emplace(
                   s,
                   LayeredTable(
                       g_, b_, false,
                       [this, s](std::uint32_t u, std::int64_t c) { return a_.at(u, c) <= s; }, d_))
               .first;
    return it->second.at(v, k) >= s;
  }
  std::int64_t next_cost(std::int64_t k, std::uint32_t e) const {
    return g_.edge_weight[e] > b_ - k ? b_ + 1 : k + g_.edge_weight[e];
  }
  /// Edge -> successor positions that the rules give at p.
  std::map<std::uint32_t, std::set<Key>> moves_of(const AdmissiblePosition& p) {
    std::map<std::uint32_t, std::set<Key>> out;
    const std::uint32_t v = p.state;
    const std::int64_t k = p.cost;
    if (g_.target(v) || k > b_) return out;
    const std::int64_t a = a_.at(v, k), c = c_.at(v, k), none = b_ + 2;
    auto put = [&](std::uint32_t e, Key q) {
      auto& set = out[e];
      if (std::get<1>(q) <= b_) set.insert(q);
    };
    const std::uint32_t e0 = g_.edge_begin[v], e1 = g_.edge_begin[v + 1];
    if (o_ == AdmissibleObjective::best_effort) {
      for (std::uint32_t e = e0; e < e1; ++e) {
        const std::uint32_t d = g_.edge_dst[e];
        const std::int64_t k2 = next_cost(k, e);
        bool ok = true;
        if (g_.eve[v] && a <= b_)
          ok = qual_ ? a_.at(d, k2) <= b_ : a_.at(d, k2) == a;
        else if (g_.eve[v] && c <= b_)
          ok = qual_ ? c_.at(d, k2) <= b_ : c_.at(d, k2) == c;
        if (ok) put(e, {d, k2, none, false});
      }
      return out;
    }
    const bool lock_ok = !p.lock && a < p.promise && exact(v, k);
    const std::int64_t t = std::min(p.promise, a);
    for (std::uint32_t e = e0; e < e1; ++e) {
      const std::uint32_t d = g_.edge_dst[e];
      const std::int64_t k2 = next_cost(k, e);
      if (p.lock) {
        if (!g_.eve[v] || a_.at(d, k2) == a) put(e, {d, k2, 0, true});
        continue;
      }
      if (g_.eve[v]) {
        if (c_.at(d, k2) < t) put(e, {d, k2, t, false});
        if (lock_ok && a_.at(d, k2) == a) put(e, {d, k2, 0, true});
        continue;
      }
      // A human move: the promise passes to the successor unless another human move could
      // keep it.
      bool kept_elsewhere = false;
      for (std::uint32_t f = e0; f < e1; ++f)
        if (f != e && c_.at(g_.edge_dst[f], next_cost(k, f)) < t) kept_elsewhere = true;
      out[e];
      if (kept_elsewhere)
        put(e, {d, k2, none, false});
      else if (c_.at(d, k2) < t)
        put(e, {d, k2, t, false});
      if (lock_ok) put(e, {d, k2, 0, true});
    }
    return out;
  }

  const TurnGame& g_;
  AdmissibleObjective o_;
  std::int64_t b_;
  bool qual_;
  Deadline d_;
  LayeredTable a_, c_;
  std::map<std::int64_t, LayeredTable> restricted_;
};

/// The refined ranking re-derived by plain Gauss-Seidel value iteration on the game
/// (no Dijkstra, no queue), and the strategy compared with it state by state.
class RefinedChecker {
 public:
  RefinedChecker(const TurnGame& g, const Deadline& d) : g_(g), d_(d) {}

  std::string check(const PermissiveStrategy& s) {
    const std::uint32_t n = g_.num_states();
    const std::vector<std::uint8_t> all(g_.num_edges(), 1);
    const auto a = iterate(true, all), c = iterate(false, all);
    std::vector<std::uint8_t> opt(g_.num_edges(), 0), hope(g_.num_edges(), 0);
    for (std::uint32_t v = 0; v < n; ++v)
      for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) {
        const auto d = g_.edge_dst[e];
        opt[e] = a[v] < kInf && (!g_.eve[v] || (a[d] < kInf && g_.edge_weight[e] + a[d] == a[v]));
        hope[e] = c[v] == kInf || c[d] < kInf;
      }
    const auto wc = iterate(false, opt), ha = iterate(true, hope);
    std::vector<std::uint8_t> safe(n);
    for (std::uint32_t v = 0; v < n; ++v) safe[v] = c[v] < kInf;
    std::vector<std::int64_t> sc;
    for (bool changed = true; changed;) {
      d_.check("admissible checker (refined)");
      changed = false;
      for (std::uint32_t v = 0; v < n; ++v) {
        if (!safe[v] || g_.target(v)) continue;
        bool some = false, every = true;
        for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) {
          if (safe[g_.edge_dst[e]])
            some = true;
          else
            every = false;
        }
        if (!some || (!g_.eve[v] && !every)) safe[v] = 0, changed = true;
      }
      if (changed) continue;
      std::vector<std::uint8_t> inside(g_.num_edges());
      for (std::uint32_t e = 0; e < g_.num_edges(); ++e) inside[e] = safe[g_.edge_dst[e]];
      sc = iterate(false, inside);
      for (std::uint32_t v = 0; v < n; ++v)
        if (safe[v] && sc[v] == kInf) safe[v] = 0, changed = true;
    }
    auto allowed = [&](std::uint32_t e) {
      const std::uint32_t v = src_[e], d = g_.edge_dst[e];
      const std::int64_t w = g_.edge_weight[e];
      if (!g_.eve[v]) return true;
      if (a[v] < kInf) return opt[e] && wc[d] < kInf && w + wc[d] == wc[v];
      if (safe[v]) return safe[d] && sc[d] < kInf && w + sc[d] == sc[v];
      if (c[v] < kInf) return hope[e] && (ha[v] == kInf || (ha[d] < kInf && w + ha[d] == ha[v]));
      return true;
    };
    return compare(s, allowed);
  }

 private:
  static constexpr std::int64_t kInf = INT64_MAX;

  std::vector<std::int64_t> iterate(bool adversarial, const std::vector<std::uint8_t>& keep) {
    const std::uint32_t n = g_.num_states();
    std::vector<std::int64_t> x(n, kInf);
    for (std::uint32_t v = 0; v < n; ++v)
      if (g_.target(v)) x[v] = 0;
    for (bool changed = true; changed;) {
      d_.check("admissible checker (refined)");
      changed = false;
      for (std::uint32_t v = 0; v < n; ++v) {
        if (g_.target(v)) continue;
        const bool max = adversarial && !g_.eve[v];
        std::int64_t best = max ? -1 : kInf;
        for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) {
          if (!keep[e]) continue;
          const std::int64_t xd = x[g_.edge_dst[e]];
          const std::int64_t y = xd == kInf ? kInf : xd + g_.edge_weight[e];
          best = max ? std::max(best, y) : std::min(best, y);
        }
        if (best < 0) best = kInf;  // a human state without kept edges: a dead end
        if (best < x[v]) x[v] = best, changed = true;
      }
    }
    return x;
  }

  std::string compare(const PermissiveStrategy& s, const std::function<bool(std::uint32_t)>& ok) {
    src_.assign(g_.num_edges(), 0);
    for (std::uint32_t v = 0; v < g_.num_states(); ++v)
      for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) src_[e] = v;
    if (s.positions.empty() || s.moves.size() != s.positions.size()) return "no positions";
    std::vector<std::int64_t> at(g_.num_states(), -1);
    for (std::uint32_t i = 0; i < s.positions.size(); ++i) {
      const auto& p = s.positions[i];
      if (p.state >= g_.num_states() || p.cost != 0 || p.lock || p.promise != kRefinedBudget + 2 ||
          at[p.state] >= 0)
        return "position " + std::to_string(i) + " is not one state's refined position";
      at[p.state] = i;
    }
    if (s.positions[0].state != g_.initial) return "position 0 is not the initial state";
    std::vector<std::uint8_t> reached(s.positions.size(), 0);
    reached[0] = 1;
    for (std::uint32_t i = 0; i < s.positions.size(); ++i) {
      const std::uint32_t v = s.positions[i].state;
      std::set<std::uint32_t> given;
      if (g_.target(v) && !s.moves[i].empty()) return "target " + g_.names[v] + " has moves";
      for (const auto& m : s.moves[i]) {
        if (m.edge < g_.edge_begin[v] || m.edge >= g_.edge_begin[v + 1])
          return "state " + g_.names[v] + ": a move that is not an edge of the state";
        const std::uint32_t d = g_.edge_dst[m.edge];
        if (m.successors.size() != 1 || at[d] < 0 || m.successors[0] != std::uint32_t(at[d]))
          return "state " + g_.names[v] + ": wrong successor position for the move to " +
                 g_.names[d];
        if (!ok(m.edge))
          return "state " + g_.names[v] + ": allows the move to " + g_.names[d] +
                 ", which the refined ranking does not";
        given.insert(m.edge);
        reached[m.successors[0]] = 1;
      }
      if (g_.target(v)) continue;
      for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e)
        if (ok(e) && !given.count(e))
          return "state " + g_.names[v] + ": misses the move to " + g_.names[g_.edge_dst[e]];
    }
    for (std::uint32_t i = 0; i < s.positions.size(); ++i)
      if (!reached[i]) return "position " + std::to_string(i) + " is not reachable";
    return "";
  }

  const TurnGame& g_;
  Deadline d_;
  std::vector<std::uint32_t> src_;
};

}  // namespace

AdmissibleCheck check_refined(const game::TurnGame& game, const PermissiveStrategy& strategy,
                              const Deadline& deadline) {
  const std::string problem = RefinedChecker(game, deadline).check(strategy);
  if (!problem.empty()) return {false, problem};
  return {true, "certified (refined ranking): " + std::to_string(strategy.positions.size()) +
                    " positions, " + std::to_string(strategy.num_allowed()) + " allowed moves"};
}

AdmissibleCheck check_admissible(const TurnGame& game, AdmissibleObjective objective,
                                 std::int64_t budget, bool best_effort_qualitative,
                                 const PermissiveStrategy& strategy, const Deadline& deadline) {
  if (budget < 0) throw Error(ErrorKind::usage, "the budget must be >= 0");
  Checker c(game, objective, budget, best_effort_qualitative, deadline);
  const std::string problem = c.check(strategy);
  if (!problem.empty()) return {false, problem};
  return {true, "certified: " + std::to_string(strategy.positions.size()) + " positions, " +
                    std::to_string(strategy.num_allowed()) + " allowed moves"};
}

}  // namespace quasar::synth
