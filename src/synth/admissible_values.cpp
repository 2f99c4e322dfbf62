// The two value backends of the admissible engines (admissible_values.hpp).
#include "synth/admissible_values.hpp"

#include <algorithm>
#include <map>
#include <queue>
#include <utility>

#include "common/error.hpp"

namespace quasar::synth::admissible_detail {
namespace {

using game::TurnGame;

std::int64_t add_checked(std::int64_t a, std::int64_t b) {
  if (a == kNoValue || b == kNoValue) return kNoValue;
  if (a > kNoValue - 1 - b) throw Error(ErrorKind::internal, "admissible: cost overflows");
  return a + b;
}

struct Reverse {
  std::vector<std::uint32_t> begin, edge;  // per destination: incoming edge indices
  std::vector<std::uint32_t> src;          // per edge
};

Reverse reverse_of(const TurnGame& g) {
  Reverse r;
  const std::uint32_t n = g.num_states();
  r.src.resize(g.num_edges());
  r.begin.assign(n + 1, 0);
  for (std::uint32_t s = 0; s < n; ++s)
    for (std::uint32_t e = g.edge_begin[s]; e < g.edge_begin[s + 1]; ++e) {
      r.src[e] = s;
      ++r.begin[g.edge_dst[e] + 1];
    }
  for (std::uint32_t s = 0; s < n; ++s) r.begin[s + 1] += r.begin[s];
  r.edge.resize(g.num_edges());
  std::vector<std::uint32_t> fill(r.begin.begin(), r.begin.end() - 1);
  for (std::uint32_t e = 0; e < g.num_edges(); ++e) r.edge[fill[g.edge_dst[e]]++] = e;
  return r;
}

/// Dial's bucket queue: distances pushed are never below the last one popped and at most
/// `max_weight` above it (Dijkstra with integer weights), so C + 1 circular buckets hold
/// them and push / pop are O(1) instead of a heap's O(log n).
class BucketQueue {
 public:
  explicit BucketQueue(std::int64_t max_weight) : buckets_(std::size_t(max_weight) + 1) {}
  void push(std::int64_t d, std::uint32_t v) {
    buckets_[std::size_t(d % std::int64_t(buckets_.size()))].push_back({d, v});
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  std::pair<std::int64_t, std::uint32_t> pop() {
    for (;; ++cursor_) {
      auto& b = buckets_[std::size_t(cursor_ % std::int64_t(buckets_.size()))];
      if (b.empty()) continue;
      const auto item = b.back();
      b.pop_back();
      --size_;
      return item;
    }
  }

 private:
  std::vector<std::vector<std::pair<std::int64_t, std::uint32_t>>> buckets_;
  std::int64_t cursor_ = 0;
  std::size_t size_ = 0;
};

/// A binary heap with the same interface, for large weights.
class HeapQueue {
 public:
  void push(std::int64_t d, std::uint32_t v) { heap_.push({d, v}); }
  bool empty() const { return heap_.empty(); }
  std::pair<std::int64_t, std::uint32_t> pop() {
    const auto item = heap_.top();
    heap_.pop();
    return item;
  }

 private:
  using Item = std::pair<std::int64_t, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap_;
};

/// `keep` (empty: every edge): the edges of the game to solve; a human state counts only
/// its kept edges.
template <class Queue>
std::vector<std::int64_t> dijkstra_with(const TurnGame& g, const Reverse& r, bool adversarial,
                                        const std::vector<std::uint8_t>& keep,
                                        std::uint64_t* settled, Queue& queue) {
  const std::uint32_t n = g.num_states();
  std::vector<std::int64_t> value(n, kNoValue), worst(n, 0);
  std::vector<std::uint32_t> pending(n);
  std::vector<std::uint8_t> done(n, 0);
  for (std::uint32_t s = 0; s < n; ++s) {
    if (keep.empty()) {
      pending[s] = g.edge_begin[s + 1] - g.edge_begin[s];
      continue;
    }
    for (std::uint32_t e = g.edge_begin[s]; e < g.edge_begin[s + 1]; ++e) pending[s] += keep[e];
  }
  for (std::uint32_t s = 0; s < n; ++s)
    if (g.target(s)) queue.push(0, s);
  std::uint64_t count = 0;
  while (!queue.empty()) {
    const auto [d, v] = queue.pop();
    if (done[v]) continue;
    done[v] = 1;
    value[v] = d;
    ++count;
    for (std::uint32_t i = r.begin[v]; i < r.begin[v + 1]; ++i) {
      const std::uint32_t e = r.edge[i], u = r.src[e];
      if (done[u] || g.target(u) || (!keep.empty() && !keep[e])) continue;
      const std::int64_t through = add_checked(d, g.edge_weight[e]);
      if (g.eve[u] || !adversarial) {
        queue.push(through, u);
      } else {
        worst[u] = std::max(worst[u], through);
        if (--pending[u] == 0) queue.push(worst[u], u);
      }
    }
  }
  if (settled) *settled = count;
  return value;
}

/// Dijkstra from the targets; `adversarial`: a human state is settled when all its
/// successors are, at the largest of their values (plus the edge cost).
std::vector<std::int64_t> dijkstra(const TurnGame& g, const Reverse& r, bool adversarial,
                                   std::uint64_t* settled,
                                   const std::vector<std::uint8_t>& keep = {}) {
  std::int64_t max_weight = 0;
  for (const std::int64_t w : g.edge_weight) max_weight = std::max(max_weight, w);
  if (max_weight <= (std::int64_t{1} << 16)) {
    BucketQueue queue(max_weight);
    return dijkstra_with(g, r, adversarial, keep, settled, queue);
  }
  HeapQueue queue;
  return dijkstra_with(g, r, adversarial, keep, settled, queue);
}

}  // namespace

std::int64_t BudgetValues::plain_coop_start(const TurnGame& game) const {
  const auto c = coop_values(game, nullptr)[game.initial];
  return c != kNoValue && c <= resolved_budget ? c : resolved_budget + 1;
}

namespace {

class FastValues : public BudgetValues {
 public:
  FastValues(const TurnGame& g,
             const std::function<std::int64_t(std::optional<std::int64_t>)>& budget_of,
             bool winning_coop, const Deadline& deadline,
             std::optional<std::pair<std::vector<std::int64_t>, std::vector<std::int64_t>>> given =
                 std::nullopt)
      : g_(g), winning_coop_(winning_coop), reverse_(reverse_of(g)) {
    if (given) {
      a_ = std::move(given->first);
      c_ = std::move(given->second);
      if (a_.size() != g.num_states() || c_.size() != g.num_states())
        throw Error(ErrorKind::internal, "admissible: given values do not fit the game");
    } else {
      a_ = dijkstra(g, reverse_, true, &iterations_adversarial);
    }
    const std::int64_t a0 = a_[g.initial];
    b_ = budget_of(a0 == kNoValue ? std::nullopt : std::optional<std::int64_t>(a0));
    if (b_ < 0) throw Error(ErrorKind::usage, "the budget must be >= 0");
    resolved_budget = b_;
    deadline.check("admissible values");
    if (!given) c_ = dijkstra(g, reverse_, false, &iterations_cooperative);
    not_exact_ = not_exact_set();
    if (winning_coop) winning_coop_table(deadline);
  }
  std::int64_t aval(std::uint32_t v, std::int64_t k) const override { return capped(a_[v], k); }
  std::int64_t cval(std::uint32_t v, std::int64_t k) const override {
    if (k > b_) return b_ + 1;
    if (winning_coop_) return cw_[std::size_t(v) * std::size_t(b_ + 1) + std::size_t(k)];
    return capped(c_[v], k);
  }
  bool exact(std::uint32_t v, std::int64_t k) const override {
    if (aval(v, k) > b_) return cval(v, k) > b_;
    return !not_exact_[v];
  }
  std::int64_t plain_coop_start(const TurnGame&) const override {
    return capped(c_[g_.initial], 0);
  }

 private:
  std::int64_t capped(std::int64_t x, std::int64_t k) const {
    return (k <= b_ && x != kNoValue && x <= b_ - k) ? k + x : b_ + 1;
  }

  // States from which some worst-case optimal strategy has a play finishing below the
  // adversarial value: along eve edges that keep the min-max value (w + A(v') = A(v)) and
  // human edges that do, up to a human edge that lowers it (A(u) > w + A(u'')).
  std::vector<std::uint8_t> not_exact_set() const {
    const std::uint32_t n = g_.num_states();
    const Reverse& r = reverse_;
    std::vector<std::uint8_t> in(n, 0);
    std::vector<std::uint32_t> stack;
    for (std::uint32_t u = 0; u < n; ++u) {
      if (g_.eve[u] || g_.target(u) || a_[u] == kNoValue) continue;
      for (std::uint32_t e = g_.edge_begin[u]; e < g_.edge_begin[u + 1]; ++e)
        if (a_[u] > add_checked(g_.edge_weight[e], a_[g_.edge_dst[e]])) {
          in[u] = 1;
          stack.push_back(u);
          break;
        }
    }
    while (!stack.empty()) {
      const std::uint32_t y = stack.back();
      stack.pop_back();
      for (std::uint32_t i = r.begin[y]; i < r.begin[y + 1]; ++i) {
        const std::uint32_t e = r.edge[i], x = r.src[e];
        if (in[x] || g_.target(x) || a_[x] == kNoValue) continue;
        if (add_checked(g_.edge_weight[e], a_[y]) != a_[x]) continue;
        in[x] = 1;
        stack.push_back(x);
      }
    }
    return in;
  }

  // Cooperative value among winning strategies at every (v, k): the least total at a
  // target over paths whose robot moves stay in the winning region; totals only decrease
  // backwards, so states are settled in increasing order of that total.
  void winning_coop_table(const Deadline& deadline) {
    const std::uint32_t n = g_.num_states();
    const std::size_t width = std::size_t(b_ + 1);
    if (n && width > (std::size_t(1) << 28) / n)
      throw Error(ErrorKind::memory_limit, "admissible-winning: budget too large to unroll");
    cw_.assign(n * width, b_ + 1);
    const Reverse& r = reverse_;
    std::vector<std::pair<std::uint32_t, std::int64_t>> stack;
    for (std::int64_t c = 0; c <= b_; ++c) {
      deadline.check("admissible-winning");
      for (std::uint32_t t = 0; t < n; ++t)
        if (g_.target(t) && cw_[t * width + std::size_t(c)] > b_) {
          cw_[t * width + std::size_t(c)] = c;
          stack.push_back({t, c});
        }
      while (!stack.empty()) {
        const auto [v, k] = stack.back();
        stack.pop_back();
        for (std::uint32_t i = r.begin[v]; i < r.begin[v + 1]; ++i) {
          const std::uint32_t e = r.edge[i], u = r.src[e];
          const std::int64_t k0 = k - g_.edge_weight[e];
          if (k0 < 0 || g_.target(u) || aval(u, k0) > b_) continue;
          std::int64_t& slot = cw_[u * width + std::size_t(k0)];
          if (slot <= b_) continue;
          slot = c;
          stack.push_back({u, k0});
        }
      }
    }
  }

  const TurnGame& g_;
  std::int64_t b_ = 0;
  bool winning_coop_;
  Reverse reverse_;
  std::vector<std::int64_t> a_, c_, cw_;
  std::vector<std::uint8_t> not_exact_;
};

/// The oracle: every value by value iteration over the unrolled positions (v, k <= B),
/// starting from "loss" everywhere but the targets and lowering until nothing changes
/// (the greatest fixpoint, which is the value also with zero-cost cycles).
class UnrolledValues : public BudgetValues {
 public:
  UnrolledValues(const TurnGame& g, std::int64_t budget, bool winning_coop,
                 const Deadline& deadline)
      : g_(g), b_(budget), width_(std::size_t(budget + 1)), deadline_(deadline) {
    resolved_budget = budget;
    const std::uint32_t n = g.num_states();
    if (n && width_ > (std::size_t(1) << 26) / n)
      throw Error(ErrorKind::memory_limit, "admissible (unrolled): budget too large to unroll");
    a_ = iterate(
        true, [](std::uint32_t, std::int64_t) { return true; }, &iterations_adversarial);
    if (winning_coop)
      c_ = iterate(
          false, [&](std::uint32_t v, std::int64_t k) { return aval(v, k) <= b_; },
          &iterations_cooperative);
    else
      c_ = iterate(
          false, [](std::uint32_t, std::int64_t) { return true; }, &iterations_cooperative);
  }
  std::int64_t aval(std::uint32_t v, std::int64_t k) const override { return at(a_, v, k); }
  std::int64_t cval(std::uint32_t v, std::int64_t k) const override { return at(c_, v, k); }
  bool exact(std::uint32_t v, std::int64_t k) const override {
    const std::int64_t s = aval(v, k);
    if (s > b_) return cval(v, k) > b_;
    // acVal: the least cooperative value among strategies guaranteeing at most s, i.e.
    // along robot moves into positions of adversarial value <= s.
    auto it = restricted_.find(s);
    if (it == restricted_.end()) {
      std::uint64_t unused = 0;
      it = restricted_
               .emplace(s,
                        iterate(
                            false, [&](std::uint32_t u, std::int64_t c) { return aval(u, c) <= s; },
                            &unused))
               .first;
    }
    return at(it->second, v, k) == s;
  }

 private:
  std::int64_t at(const std::vector<std::int64_t>& t, std::uint32_t v, std::int64_t k) const {
    return k > b_ ? b_ + 1 : t[v * width_ + std::size_t(k)];
  }
  /// `allowed(v', k')`: may a robot move enter (v', k')? (The human's moves are free.)
  template <class Allowed>
  std::vector<std::int64_t> iterate(bool adversarial, Allowed allowed,
                                    std::uint64_t* sweeps) const {
    const std::uint32_t n = g_.num_states();
    std::vector<std::int64_t> w(n * width_, b_ + 1);
    for (std::uint32_t v = 0; v < n; ++v)
      if (g_.target(v))
        for (std::int64_t k = 0; k <= b_; ++k) w[v * width_ + std::size_t(k)] = k;
    bool changed = true;
    *sweeps = 0;
    while (changed) {
      deadline_.check("admissible value iteration");
      changed = false;
      ++*sweeps;
      for (std::uint32_t v = 0; v < n; ++v) {
        if (g_.target(v)) continue;
        for (std::int64_t k = 0; k <= b_; ++k) {
          const bool eve = g_.eve[v];
          std::int64_t best = (eve || !adversarial) ? b_ + 1 : -1;
          for (std::uint32_t e = g_.edge_begin[v]; e < g_.edge_begin[v + 1]; ++e) {
            const std::int64_t k2 = g_.edge_weight[e] > b_ - k ? b_ + 1 : k + g_.edge_weight[e];
            const std::uint32_t d = g_.edge_dst[e];
            std::int64_t x = at(w, d, k2);
            if (eve && k2 <= b_ && !allowed(d, k2)) x = b_ + 1;
            best = (eve || !adversarial) ? std::min(best, x) : std::max(best, x);
          }
          if (best < 0 || !allowed(v, k)) best = b_ + 1;  // a dead end, or outside the region
          std::int64_t& slot = w[v * width_ + std::size_t(k)];
          if (best < slot) {
            slot = best;
            changed = true;
          }
        }
      }
    }
    return w;
  }

  const TurnGame& g_;
  std::int64_t b_;
  std::size_t width_;
  Deadline deadline_;
  std::vector<std::int64_t> a_, c_;
  mutable std::map<std::int64_t, std::vector<std::int64_t>> restricted_;
};

}  // namespace

std::vector<std::int64_t> minmax_values(const TurnGame& game, std::uint64_t* settled) {
  return dijkstra(game, reverse_of(game), true, settled);
}
std::vector<std::int64_t> coop_values(const TurnGame& game, std::uint64_t* settled) {
  return dijkstra(game, reverse_of(game), false, settled);
}

std::vector<std::int64_t> restricted_values(const TurnGame& game, bool adversarial,
                                            const std::vector<std::uint8_t>& keep) {
  return dijkstra(game, reverse_of(game), adversarial, nullptr, keep);
}

std::unique_ptr<BudgetValues> fast_values(
    const TurnGame& game, const std::function<std::int64_t(std::optional<std::int64_t>)>& budget_of,
    bool winning_coop, const Deadline& deadline) {
  return std::make_unique<FastValues>(game, budget_of, winning_coop, deadline);
}
std::unique_ptr<BudgetValues> given_values(
    const TurnGame& game, std::vector<std::int64_t> aval, std::vector<std::int64_t> cval,
    const std::function<std::int64_t(std::optional<std::int64_t>)>& budget_of, bool winning_coop,
    const Deadline& deadline) {
  return std::make_unique<FastValues>(game, budget_of, winning_coop, deadline,
                                      std::make_pair(std::move(aval), std::move(cval)));
}

std::unique_ptr<BudgetValues> unrolled_values(const TurnGame& game, std::int64_t budget,
                                              bool winning_coop, const Deadline& deadline) {
  return std::make_unique<UnrolledValues>(game, budget, winning_coop, deadline);
}

}  // namespace quasar::synth::admissible_detail
