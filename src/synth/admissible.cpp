// Admissible, admissible-winning and best-effort permissive strategies (admissible.hpp);
// the rules are those of docs/semantics.md "Admissible and best-effort strategies".
#include "synth/admissible.hpp"

#include <algorithm>
#include <deque>
#include <utility>

#include "common/error.hpp"
#include "synth/admissible_refined.hpp"
#include "synth/admissible_values.hpp"

namespace quasar::synth {
namespace {

using admissible_detail::BudgetValues;
using game::TurnGame;

/// The builder's index of positions: open addressing in one flat array (a node per
/// position in a std::unordered_map cost more than the search itself on ARIA LAB, where
/// there are millions of positions).
class PositionIndex {
 public:
  /// The index of `p`, inserting it as `next` when absent (then `fresh`).
  std::pair<std::uint32_t, bool> insert(const AdmissiblePosition& p, std::uint32_t next) {
    if (2 * (used_ + 1) > slots_.size()) grow();
    std::size_t i = hash(p) & (slots_.size() - 1);
    while (slots_[i].index != kEmpty) {
      if (slots_[i].key == p) return {slots_[i].index, false};
      i = (i + 1) & (slots_.size() - 1);
    }
    slots_[i] = {p, next};
    ++used_;
    return {next, true};
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  struct Slot {
    AdmissiblePosition key;
    std::uint32_t index = kEmpty;
  };
  static std::size_t hash(const AdmissiblePosition& p) {
    // splitmix64's finaliser over the fields: every bit of each field reaches every bit.
    std::uint64_t h = (std::uint64_t{p.state} << 1 | (p.lock ? 1u : 0u)) * 0x9e3779b97f4a7c15ull;
    h ^= std::uint64_t(p.cost) + 0x632be59bd9b4e019ull + (h << 6) + (h >> 2);
    h ^= std::uint64_t(p.promise) * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
    h *= 0x94d049bb133111ebull;
    return std::size_t(h ^ (h >> 29));
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 1024 : 2 * old.size(), Slot{});
    for (const Slot& s : old) {
      if (s.index == kEmpty) continue;
      std::size_t i = hash(s.key) & (slots_.size() - 1);
      while (slots_[i].index != kEmpty) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = s;
    }
  }
  std::vector<Slot> slots_;
  std::size_t used_ = 0;
};

class Builder {
 public:
  Builder(const TurnGame& g, const BudgetValues& val, const AdmissibleOptions& o)
      : g_(g), val_(val), o_(o), b_(o.budget), none_(o.budget + 2) {}

  PermissiveStrategy run() {
    intern({g_.initial, 0, none_, false});
    std::uint64_t steps = 0;
    while (!work_.empty()) {
      if ((++steps & 1023u) == 0) o_.deadline.check("admissible strategy");
      const std::uint32_t i = work_.front();
      work_.pop_front();
      expand(i);
    }
    return std::move(out_);
  }

 private:
  std::int64_t next_cost(std::int64_t k, std::uint32_t e) const {
    const std::int64_t w = g_.edge_weight[e];
    return w > b_ - k ? b_ + 1 : k + w;
  }

  /// Adds position p (if within the budget) to `succ`.
  void add(std::vector<std::uint32_t>& succ, AdmissiblePosition p) {
    if (p.cost > b_) return;
    if (p.lock) p.promise = 0;
    const std::uint32_t i = intern(p);
    if (std::find(succ.begin(), succ.end(), i) == succ.end()) succ.push_back(i);
  }

  std::uint32_t intern(const AdmissiblePosition& p) {
    const auto [index, fresh] = index_.insert(p, std::uint32_t(out_.positions.size()));
    if (fresh) {
      out_.positions.push_back(p);
      out_.moves.emplace_back();
      work_.push_back(index);
    }
    return index;
  }

  void expand(std::uint32_t i) {
    const AdmissiblePosition p = out_.positions[i];
    const std::uint32_t v = p.state;
    if (g_.target(v) || p.cost > b_) return;
    std::vector<AllowedMove> moves;
    if (o_.objective == AdmissibleObjective::best_effort)
      moves = best_effort_moves(p);
    else if (g_.eve[v])
      moves = robot_moves(p);
    else
      moves = human_moves(p);
    out_.moves[i] = std::move(moves);
  }

  // A robot move is allowed if it keeps a promise — the play can still finish
  // cooperatively below every open promise and below this position's adversarial value —
  // or, where every worst-case optimal strategy gets exactly the adversarial value,
  // if it is worst-case optimal (then the strategy is locked to it).
  std::vector<AllowedMove> robot_moves(const AdmissiblePosition& p) {
    const std::uint32_t v = p.state;
    const std::int64_t k = p.cost, a = val_.aval(v, k);
    const bool may_lock = !p.lock && val_.exact(v, k) && a < p.promise;
    const std::int64_t t = std::min(p.promise, a);
    std::vector<AllowedMove> moves;
    for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) {
      const std::uint32_t d = g_.edge_dst[e];
      const std::int64_t k2 = next_cost(k, e);
      bool ok = false;
      AllowedMove m{e, {}};
      if (p.lock) {
        if (val_.aval(d, k2) == a) ok = true, add(m.successors, {d, k2, 0, true});
      } else {
        if (val_.cval(d, k2) < t) ok = true, add(m.successors, {d, k2, t, false});
        if (may_lock && val_.aval(d, k2) == a) ok = true, add(m.successors, {d, k2, 0, true});
      }
      if (ok) moves.push_back(std::move(m));
    }
    return moves;
  }

  // Every human move; its successor keeps the open promise unless another human move
  // could finish cooperatively below it (the strategy keeps the promise there instead).
  std::vector<AllowedMove> human_moves(const AdmissiblePosition& p) {
    const std::uint32_t v = p.state;
    const std::int64_t k = p.cost, a = val_.aval(v, k);
    const bool may_lock = !p.lock && val_.exact(v, k) && a < p.promise;
    const std::int64_t t = std::min(p.promise, a);
    // The two least cooperative values among the successors: the least over the others.
    std::int64_t best = b_ + 1, second = b_ + 1;
    std::uint32_t best_edge = g_.edge_begin[v + 1];
    for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) {
      const std::int64_t c = val_.cval(g_.edge_dst[e], next_cost(k, e));
      if (c < best) {
        second = best, best = c, best_edge = e;
      } else if (c < second) {
        second = c;
      }
    }
    std::vector<AllowedMove> moves;
    for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) {
      const std::uint32_t d = g_.edge_dst[e];
      const std::int64_t k2 = next_cost(k, e);
      AllowedMove m{e, {}};
      if (p.lock) {
        add(m.successors, {d, k2, 0, true});
      } else {
        const std::int64_t others = e == best_edge ? second : best;
        if (others < t)
          add(m.successors, {d, k2, none_, false});
        else if (val_.cval(d, k2) < t)
          add(m.successors, {d, k2, t, false});
        if (may_lock) add(m.successors, {d, k2, 0, true});
      }
      moves.push_back(std::move(m));
    }
    return moves;
  }

  // Best effort (memoryless over (state, cost)): where the task can be forced, the moves
  // that keep it forced (quantitative: at the least worst-case cost); where it can only
  // be finished with help, the moves that keep that possible (quantitative: at the least
  // cooperative cost); anywhere else, every move.
  std::vector<AllowedMove> best_effort_moves(const AdmissiblePosition& p) {
    const std::uint32_t v = p.state;
    const std::int64_t k = p.cost, a = val_.aval(v, k), c = val_.cval(v, k);
    std::vector<AllowedMove> moves;
    for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) {
      const std::uint32_t d = g_.edge_dst[e];
      const std::int64_t k2 = next_cost(k, e);
      bool ok = true;
      if (g_.eve[v] && a <= b_)
        ok = o_.qualitative ? val_.aval(d, k2) <= b_ : val_.aval(d, k2) == a;
      else if (g_.eve[v] && c <= b_)
        ok = o_.qualitative ? val_.cval(d, k2) <= b_ : val_.cval(d, k2) == c;
      if (!ok) continue;
      AllowedMove m{e, {}};
      add(m.successors, {d, k2, none_, false});
      moves.push_back(std::move(m));
    }
    return moves;
  }

  const TurnGame& g_;
  const BudgetValues& val_;
  const AdmissibleOptions& o_;
  std::int64_t b_, none_;
  PermissiveStrategy out_;
  PositionIndex index_;
  std::deque<std::uint32_t> work_;
};

/// The budget-unrolled graph reachable from (initial, 0): positions and edges within B.
/// A dense bit table while |S| x (B + 1) is small, a hash set beyond.
void count_unrolled(const TurnGame& g, std::int64_t b, AdmissibleResult& r) {
  const std::uint64_t width = std::uint64_t(b) + 1;
  const bool dense = width <= (std::uint64_t(1) << 32) / std::max<std::uint64_t>(1, g.num_states());
  std::vector<bool> table(dense ? width * g.num_states() : 0);
  std::unordered_map<std::uint64_t, char> sparse;
  auto first_visit = [&](std::uint64_t key) {
    if (!dense) return sparse.emplace(key, 1).second;
    if (table[key]) return false;
    table[key] = true;
    return true;
  };
  std::vector<std::pair<std::uint32_t, std::int64_t>> stack{{g.initial, 0}};
  first_visit(g.initial * width);
  std::uint64_t states = 1, edges = 0;
  while (!stack.empty()) {
    const auto [v, k] = stack.back();
    stack.pop_back();
    if (g.target(v)) continue;
    for (std::uint32_t e = g.edge_begin[v]; e < g.edge_begin[v + 1]; ++e) {
      if (g.edge_weight[e] > b - k) continue;
      ++edges;
      const std::int64_t k2 = k + g.edge_weight[e];
      if (first_visit(g.edge_dst[e] * width + std::uint64_t(k2))) {
        ++states;
        stack.push_back({g.edge_dst[e], k2});
      }
    }
  }
  r.unrolled_states = states;
  r.unrolled_edges = edges;
}

}  // namespace

std::uint64_t PermissiveStrategy::num_allowed() const {
  std::uint64_t n = 0;
  for (const auto& m : moves) n += m.size();
  return n;
}

std::optional<std::int64_t> min_budget(const game::TurnGame& game) {
  const auto a = admissible_detail::minmax_values(game, nullptr);
  if (a[game.initial] == admissible_detail::kNoValue) return std::nullopt;
  return a[game.initial];
}

std::optional<std::int64_t> cooperative_value(const game::TurnGame& game) {
  const auto c = admissible_detail::coop_values(game, nullptr);
  if (c[game.initial] == admissible_detail::kNoValue) return std::nullopt;
  return c[game.initial];
}

namespace {

/// The refined ranking: budget-free, one position per reachable state.
AdmissibleResult solve_refined(const game::TurnGame& game, const AdmissibleOptions& options) {
  if (options.objective != AdmissibleObjective::admissible)
    throw Error(ErrorKind::usage,
                "the refined ranking orders admissible strategies: it needs "
                "--objective admissible");
  const auto ranking = admissible_detail::refined_ranking(game, options.deadline);
  AdmissibleResult r;
  r.objective = options.objective;
  r.ranking = AdmissibleRanking::refined;
  r.budget = kRefinedBudget;
  if (ranking.aval[game.initial] != admissible_detail::kNoValue)
    r.value = ranking.aval[game.initial];
  if (ranking.cval[game.initial] != admissible_detail::kNoValue)
    r.coop_value = ranking.cval[game.initial];
  r.strategy = admissible_detail::refined_strategy(game, ranking);
  r.regions = ranking.region;
  return r;
}

/// B from the options, checked: budget_of(min budget) when set, else options.budget.
std::function<std::int64_t(std::optional<std::int64_t>)> checked_budget(
    const AdmissibleOptions& options) {
  return [&options](std::optional<std::int64_t> min) {
    const std::int64_t b = options.budget_of ? options.budget_of(min) : options.budget;
    if (b < 0) throw Error(ErrorKind::usage, "the budget must be >= 0");
    if (b > (std::int64_t(1) << 40)) throw Error(ErrorKind::usage, "the budget must be <= 2^40");
    return b;
  };
}

AdmissibleResult solve_with(const game::TurnGame& game, const AdmissibleOptions& options,
                            const admissible_detail::BudgetValues& values_ref);

}  // namespace

AdmissibleResult solve_admissible(const game::TurnGame& game, const AdmissibleOptions& options) {
  if (options.ranking == AdmissibleRanking::refined) return solve_refined(game, options);
  const bool winning = options.objective == AdmissibleObjective::admissible_winning;
  std::unique_ptr<admissible_detail::BudgetValues> values;
  if (options.backend == AdmissibleBackend::fast) {
    values =
        admissible_detail::fast_values(game, checked_budget(options), winning, options.deadline);
  } else {
    const std::int64_t b =
        checked_budget(options)(options.budget_of ? min_budget(game) : std::nullopt);
    values = admissible_detail::unrolled_values(game, b, winning, options.deadline);
  }
  return solve_with(game, options, *values);
}

AdmissibleResult solve_admissible_with_values(const game::TurnGame& game,
                                              const AdmissibleOptions& options,
                                              std::vector<std::int64_t> aval,
                                              std::vector<std::int64_t> cval) {
  if (options.ranking == AdmissibleRanking::refined)
    throw Error(ErrorKind::usage, "the refined ranking is not available with given values");
  const bool winning = options.objective == AdmissibleObjective::admissible_winning;
  const auto values = admissible_detail::given_values(
      game, std::move(aval), std::move(cval), checked_budget(options), winning, options.deadline);
  return solve_with(game, options, *values);
}

namespace {

AdmissibleResult solve_with(const game::TurnGame& game, const AdmissibleOptions& options,
                            const admissible_detail::BudgetValues& values_ref) {
  const auto* values = &values_ref;
  const bool winning = options.objective == AdmissibleObjective::admissible_winning;
  AdmissibleOptions resolved = options;
  resolved.budget = values->resolved_budget;
  const std::int64_t b = values->resolved_budget;
  AdmissibleResult r;
  r.objective = options.objective;
  r.budget = b;
  r.iterations_adversarial = values->iterations_adversarial;
  r.iterations_cooperative = values->iterations_cooperative;
  if (const auto a = values->aval(game.initial, 0); a <= b) r.value = a;
  // The reported cooperative value is the unrestricted one (for admissible-winning too).
  if (const auto c = values->plain_coop_start(game); c <= b) r.coop_value = c;
  if (options.count_unrolled) count_unrolled(game, b, r);
  if (winning && !r.value) {
    r.exists = false;
    return r;
  }
  r.strategy = Builder(game, *values, resolved).run();
  return r;
}

}  // namespace

std::vector<std::vector<std::uint32_t>> allowed_by_state(const game::TurnGame& game,
                                                         const PermissiveStrategy& strategy) {
  std::vector<std::vector<std::uint32_t>> out(game.num_states());
  for (std::size_t i = 0; i < strategy.positions.size(); ++i) {
    const std::uint32_t v = strategy.positions[i].state;
    if (!game.eve[v]) continue;
    for (const auto& m : strategy.moves[i]) out[v].push_back(game.edge_dst[m.edge]);
  }
  for (auto& s : out) {
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
  }
  return out;
}

}  // namespace quasar::synth
