// Compact explicit engine (see compact.hpp). The sweep structure follows explicit.cpp's
// value_iteration so that W_k, iterations() and the zero-cost tie-break are the same.
#include "synth/compact.hpp"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "common/checked.hpp"
#include "common/error.hpp"

namespace quasar::synth {
namespace {

using dd::kInf;
using dd::Value;
using game::CompactGame;

// Sums saturate (add_saturating), as the graph engine: an overflowing choice is worse than
// every representable one; the solve reports an overflow if the initial value saturated.

/// CSR of `count` lists filled by two passes over `for_each(add)`.
struct Csr {
  std::vector<std::uint32_t> begin, items;
  template <class ForEach>
  Csr(std::uint32_t count, const ForEach& for_each) : begin(std::size_t(count) + 1, 0) {
    for_each([&](std::uint32_t key, std::uint32_t) { ++begin[key + 1]; });
    for (std::uint32_t i = 0; i < count; ++i) begin[i + 1] += begin[i];
    items.resize(begin[count]);
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for_each([&](std::uint32_t key, std::uint32_t item) { items[fill[key]++] = item; });
  }
  std::span<const std::uint32_t> operator[](std::uint32_t key) const {
    return {items.data() + begin[key], items.data() + begin[key + 1]};
  }
  std::uint64_t bytes() const { return (begin.capacity() + items.capacity()) * 4ull; }
};

/// Calls f(y) for every non-excluded human response of choice c (not the pass).
template <class F>
void for_each_human(const CompactGame& g, std::uint32_t c, const F& f) {
  const std::uint32_t base_state = g.base(c);
  const auto hs = g.human(base_state);
  const auto ex = g.exclusions(c);
  std::size_t e = 0;
  for (std::uint32_t i = 0; i < hs.size(); ++i) {
    if (e < ex.size() && ex[e] == i) {
      ++e;
      continue;
    }
    f(hs[i]);
  }
}

}  // namespace

dd::Value CompactSolution::q_value(std::uint32_t c, std::uint32_t z) const {
  const CompactGame& g = *game_;
  const bool adversarial = objective_ != Objective::coop;
  const std::uint32_t t = g.target[c];
  Value m = w_[std::size_t(t) * nz_ + next_z(t, z)];
  if (adversarial && m == kInf) return kInf;
  bool dead = false;
  for_each_human(g, c, [&](std::uint32_t y) {
    const Value v = w_[std::size_t(y) * nz_ + next_z(y, z)];
    if (adversarial) {
      if (v == kInf) dead = true;
      m = std::max(m, v);
    } else {
      m = std::min(m, v);
    }
  });
  if (dead) return kInf;
  return add_saturating(objective_ == Objective::qual ? 1 : g.choice_cost[c], m);
}

dd::Value CompactSolution::initial_value() const {
  const Value v = value_at(game_->initial, z0_);
  return objective_ == Objective::qual && v != kInf ? 0 : v;
}

dd::Value CompactSolution::value_at(std::uint32_t id, std::uint32_t z) const {
  if (id >= game_->num_ids() || z >= nz_) return kInf;
  return w_[std::size_t(id) * nz_ + z];
}

dd::Value CompactSolution::value(std::span<const std::uint32_t> state,
                                 std::uint32_t dfa_state) const {
  const Value v = value_at(game_->find(state), dfa_state);
  return objective_ == Objective::qual && v != kInf ? 0 : v;
}

std::vector<std::uint32_t> CompactSolution::optimal_choices(std::uint32_t id,
                                                            std::uint32_t z) const {
  std::vector<std::uint32_t> out;
  const CompactGame& g = *game_;
  if (id >= g.num_ids() || z >= nz_ || !g.reachable[id] || accepting_[z]) return out;
  const std::size_t p = std::size_t(id) * nz_ + z;
  const Value w = w_[p];
  if (w == kInf) return out;
  if (!best_.empty()) {
    out.push_back(best_[p]);
  } else {
    for (std::uint32_t c = g.choice_begin[id]; c < g.choice_end[id]; ++c)
      if (q_value(c, z) == w) out.push_back(c);
  }
  std::sort(out.begin(), out.end(),
            [&](std::uint32_t a, std::uint32_t b) { return g.choice_op[a] < g.choice_op[b]; });
  return out;
}

std::vector<std::uint32_t> CompactSolution::optimal_ops(std::span<const std::uint32_t> state,
                                                        std::uint32_t dfa_state) const {
  std::vector<std::uint32_t> ops;
  for (std::uint32_t c : optimal_choices(game_->find(state), dfa_state))
    ops.push_back(game_->choice_op[c]);
  return ops;
}

EngineStats CompactSolution::engine_stats() const {
  EngineStats st;
  st.reachable_states = game_->num_reachable;
  st.product_states = domain_states_;
  st.game_edges = game_->reference_edges();
  st.stored_responses = game_->human_target.size();
  st.memory_bytes = memory_bytes_;
  st.dijkstra = 0;
  return st;
}

void CompactSolution::build_labels(const game::DfaView& dfa) {
  // Labels: the DFA reads only the propositions, which take few distinct values.
  const CompactGame& g = *game_;
  const std::uint32_t nz = nz_;
  const std::size_t np = dfa.props.size();
  std::unordered_map<std::string, std::uint32_t> index;
  std::vector<std::string> labels;
  std::string key(np, '0');
  label_.resize(g.num_ids());
  for (std::uint32_t id = 0; id < g.num_ids(); ++id) {
    const auto v = g.values(id);
    for (std::size_t i = 0; i < np; ++i) key[i] = game::holds(dfa.props[i], v) ? '1' : '0';
    auto [it, fresh] = index.emplace(key, std::uint32_t(labels.size()));
    if (fresh) labels.push_back(key);
    label_[id] = it->second;
  }
  std::unique_ptr<bool[]> letter(new bool[np ? np : 1]);
  step_.resize(labels.size() * nz);
  for (std::size_t l = 0; l < labels.size(); ++l) {
    for (std::size_t i = 0; i < np; ++i) letter[i] = labels[l][i] == '1';
    for (std::uint32_t z = 0; z < nz; ++z) {
      const std::uint32_t z2 = dfa.step(z, std::span<const bool>(letter.get(), np));
      if (z2 >= nz) throw Error(ErrorKind::internal, "DFA step out of range");
      step_[l * nz + z] = z2;
    }
  }
}

std::vector<std::uint8_t> CompactSolution::solved_domain(const game::DfaView& dfa,
                                                         const CompactOptions& options) {
  const CompactGame& g = *game_;
  const std::uint32_t nz = nz_;
  std::vector<std::uint8_t> in_dom(std::size_t(g.num_ids()) * nz, 0);
  if (options.full_product) {
    for (std::uint32_t id = 0; id < g.num_ids(); ++id)
      if (g.reachable[id]) std::fill_n(in_dom.begin() + std::size_t(id) * nz, nz, 1);
  } else {
    std::vector<std::uint32_t> queue{g.initial * nz + dfa.initial};
    in_dom[queue[0]] = 1;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      if ((qi & 0xfff) == 0) options.deadline.check("product");
      const std::uint32_t s = queue[qi] / nz, z = queue[qi] % nz;
      if (dfa.accepting[z]) continue;
      auto visit = [&](std::uint32_t y) {
        const std::uint32_t q = y * nz + next_z(y, z);
        if (!in_dom[q]) {
          in_dom[q] = 1;
          queue.push_back(q);
        }
      };
      for (std::uint32_t c = g.choice_begin[s]; c < g.choice_end[s]; ++c) {
        visit(g.target[c]);
        for_each_human(g, c, visit);
      }
    }
  }
  for (std::uint8_t d : in_dom) domain_states_ += d;
  return in_dom;
}

/// The value-iteration sweeps of solve_compact over the solved domain: per sweep the
/// (base, z) aggregates M and the product states that see a changed successor are
/// recomputed, the improved values applied together (Jacobi, as explicit.cpp).
struct CompactSolution::Sweep {
  CompactSolution& S;
  const CompactGame& g;
  const game::DfaView& dfa;
  const CompactOptions& options;
  const std::vector<std::uint8_t>& in_dom;
  const std::uint32_t nz;
  const bool adversarial, qual, zero_cost, alternating;
  const Csr pass_rev, human_rev;  // choices by pass target, bases by human successor
  std::vector<Value> m;           // M(b, z)
  std::vector<std::uint32_t> changed, dirty, cand;
  std::vector<std::uint8_t> is_dirty, is_cand;
  std::vector<std::pair<std::uint32_t, Value>> updates;

  Sweep(CompactSolution& s, const game::DfaView& d, const CompactOptions& o,
        const std::vector<std::uint8_t>& dom, bool zc)
      : S(s),
        g(*s.game_),
        dfa(d),
        options(o),
        in_dom(dom),
        nz(s.nz_),
        adversarial(s.objective_ != Objective::coop),
        qual(s.objective_ == Objective::qual),
        zero_cost(zc),
        alternating(g.turns == game::TurnModel::alternating),
        pass_rev(g.num_ids(),
                 [&](const auto& add) {
                   for (std::uint32_t c = 0; c < g.num_choices(); ++c) add(g.target[c], c);
                 }),
        human_rev(g.num_ids(), [&](const auto& add) {
          for (std::uint32_t base_state = 0; base_state < g.num_ids(); ++base_state)
            for (std::uint32_t y : g.human(base_state)) add(y, base_state);
        }) {
    const std::size_t n = dom.size();
    S.w_.assign(n, kInf);
    m.assign(n, kInf);
    if (adversarial)
      for (std::uint32_t base_state = 0; base_state < g.num_ids(); ++base_state)
        if (g.human(base_state).empty())
          std::fill_n(m.begin() + std::size_t(base_state) * nz, nz, 0);
    if (zero_cost) S.best_.assign(n, 0xffffffffu);
    is_dirty.assign(n, 0);
    is_cand.assign(n, 0);
    for (std::uint32_t p = 0; p < n; ++p)
      if (in_dom[p] && dfa.accepting[p % nz]) {
        S.w_[p] = 0;
        changed.push_back(p);
      }
    S.memory_bytes_ = g.memory_bytes() + pass_rev.bytes() + human_rev.bytes() +
                      std::uint64_t(n) * (2 * sizeof(Value) + 3) + S.best_.capacity() * 4ull;
  }

  void add_cand(std::uint32_t s, std::uint32_t z) {
    const std::uint32_t p = s * nz + z;
    if (!is_cand[p] && in_dom[p] && !dfa.accepting[z]) {
      is_cand[p] = 1;
      cand.push_back(p);
    }
  }
  /// Which (base, z) aggregates and which product states see a changed successor.
  void collect() {
    cand.clear();
    dirty.clear();
    for (std::uint32_t p : changed) {
      const std::uint32_t y = p / nz, z2 = p % nz;
      for (std::uint32_t z = 0; z < nz; ++z) {
        if (S.next_z(y, z) != z2) continue;
        for (std::uint32_t c : pass_rev[y]) add_cand(g.choice_state[c], z);
        for (std::uint32_t base_state : human_rev[y]) {
          const std::uint32_t q = base_state * nz + z;
          if (!is_dirty[q]) {
            is_dirty[q] = 1;
            dirty.push_back(q);
          }
        }
      }
    }
  }
  /// Recomputes the dirty aggregates; their choices become candidates.
  void refresh_aggregates() {
    for (std::uint32_t q : dirty) {
      is_dirty[q] = 0;
      const std::uint32_t base_state = q / nz, z = q % nz;
      Value agg = adversarial ? 0 : kInf;
      for (std::uint32_t y : g.human(base_state)) {
        const Value v = S.w_[std::size_t(y) * nz + S.next_z(y, z)];
        agg = adversarial ? std::max(agg, v) : std::min(agg, v);
      }
      m[q] = agg;
      // Choices whose human responses are H(b).
      if (alternating) {
        for (std::uint32_t c = g.choice_begin[base_state]; c < g.choice_end[base_state]; ++c)
          add_cand(g.choice_state[c], z);
      } else {
        for (std::uint32_t c : pass_rev[base_state]) add_cand(g.choice_state[c], z);
      }
    }
  }
  Value evaluate(std::uint32_t c, std::uint32_t z, std::uint32_t p_base) const {
    if (!g.exclusions(c).empty()) return S.q_value(c, z);
    const std::uint32_t t = g.target[c];
    const Value pass = S.w_[std::size_t(t) * nz + S.next_z(t, z)];
    const Value h = m[p_base];
    const Value v = adversarial ? std::max(pass, h) : std::min(pass, h);
    return add_saturating(qual ? 1 : g.choice_cost[c], v);
  }
  /// The best choice of every candidate; improvements are collected in `updates`.
  void best_choices() {
    updates.clear();
    std::size_t done = 0;
    for (std::uint32_t p : cand) {
      is_cand[p] = 0;
      const std::uint32_t s = p / nz, z = p % nz;
      Value bestq = kInf;
      std::uint32_t bestc = 0xffffffffu;
      for (std::uint32_t c = g.choice_begin[s]; c < g.choice_end[s]; ++c) {
        const Value q = evaluate(c, z, g.base(c) * nz + z);
        if (q < bestq || (q == bestq && q != kInf && g.choice_op[c] < g.choice_op[bestc])) {
          bestq = q;
          bestc = c;
        }
      }
      if (bestq < S.w_[p]) {
        updates.emplace_back(p, bestq);
        if (zero_cost) S.best_[p] = bestc;
      }
      if ((++done & 0xfff) == 0) options.deadline.check("value iteration");
    }
  }
  /// Sweeps to the fixpoint (qualitative: until the initial state is winning).
  std::uint32_t run() {
    const std::uint32_t init = g.initial * nz + dfa.initial;
    std::uint32_t k = 0;
    if (options.progress) options.progress->phase(qual ? "attractor" : "value iteration");
    while (!changed.empty()) {
      if (qual && S.w_[init] != kInf) break;  // the initial state is winning at layer k
      options.deadline.check(qual ? "attractor" : "value iteration");
      collect();
      refresh_aggregates();
      best_choices();
      ++k;
      changed.clear();
      for (auto [p, v] : updates) {
        S.w_[p] = v;
        changed.push_back(p);
      }
      if (options.progress) options.progress->step(k, 0);
    }
    return k;
  }
};

std::unique_ptr<CompactSolution> solve_compact(std::shared_ptr<const game::CompactGame> game,
                                               const game::DfaView& dfa, Objective objective,
                                               const CompactOptions& options) {
  const CompactGame& g = *game;
  const std::uint32_t nz = dfa.num_states;
  if (nz == 0 || dfa.accepting.size() != nz || !dfa.step || dfa.initial >= nz)
    throw Error(ErrorKind::usage, "solve_compact: malformed DFA view");
  for (const auto& pr : dfa.props)
    if (pr.var >= g.num_vars)
      throw Error(ErrorKind::usage, "solve_compact: proposition '" + pr.name + "' out of range");
  const std::uint64_t n64 = std::uint64_t(g.num_ids()) * nz;
  if (n64 >= 0xffffffffull)
    throw Error(ErrorKind::memory_limit,
                "product too large for 32-bit indices (" + std::to_string(n64) + " states)");

  std::unique_ptr<CompactSolution> sol(new CompactSolution());
  CompactSolution& S = *sol;
  S.game_ = game;
  S.objective_ = objective;
  S.nz_ = nz;
  S.z0_ = dfa.initial;
  S.accepting_ = dfa.accepting;
  S.build_labels(dfa);
  bool zero_cost = false;
  for (std::int64_t c : g.choice_cost) {
    if (c < 0) throw Error(ErrorKind::usage, "synth: negative action cost");
    zero_cost = zero_cost || c == 0;
  }
  zero_cost = zero_cost && objective != Objective::qual;
  const std::vector<std::uint8_t> in_dom = S.solved_domain(dfa, options);
  CompactSolution::Sweep sweep(S, dfa, options, in_dom, zero_cost);
  S.iterations_ = sweep.run();
  if (S.w_[g.initial * nz + dfa.initial] == kOverflowCost)
    throw value_overflow_error("explicit engine");
  return sol;
}

}  // namespace quasar::synth
