// Product of an explicit game with a DFA (REFERENCE-SEMANTICS.md §4.2).
#include <memory>
#include <string>
#include <tuple>
#include <unordered_map>

#include "common/error.hpp"
#include "game/explicit_game.hpp"

namespace quasar::game {

std::uint64_t ProductGame::num_accepting() const {
  std::uint64_t n = 0;
  for (auto a : accepting) n += a != 0;
  return n;
}

namespace {

// Open-addressing map from 64-bit keys to dense ids.
class KeyIndex {
 public:
  KeyIndex() : slots_(1024, kEmpty) {}
  // Returns (id, inserted); the id of a new key is `next`.
  std::pair<std::uint32_t, bool> intern(std::uint64_t key, std::uint32_t next) {
    std::size_t mask = slots_.size() - 1;
    std::size_t p = mix(key) & mask;
    while (slots_[p].key != kEmptyKey) {
      if (slots_[p].key == key) return {slots_[p].id, false};
      p = (p + 1) & mask;
    }
    slots_[p] = {key, next};
    if (++count_ * 2 > slots_.size()) grow();
    return {next, true};
  }

 private:
  struct Slot {
    std::uint64_t key;
    std::uint32_t id;
  };
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t(0);
  static constexpr Slot kEmpty{kEmptyKey, 0};
  static std::uint64_t mix(std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    return h;
  }
  void grow() {
    std::vector<Slot> bigger(slots_.size() * 2, kEmpty);
    std::size_t mask = bigger.size() - 1;
    for (const Slot& s : slots_) {
      if (s.key == kEmptyKey) continue;
      std::size_t p = mix(s.key) & mask;
      while (bigger[p].key != kEmptyKey) p = (p + 1) & mask;
      bigger[p] = s;
    }
    slots_.swap(bigger);
  }
  std::vector<Slot> slots_;
  std::size_t count_ = 0;
};

}  // namespace

ProductGame build_product(const ExplicitGame& game, const DfaView& dfa,
                          const ExploreOptions& options) {
  const GameGraph& g = game.graph;
  if (dfa.num_states == 0 || dfa.accepting.size() != dfa.num_states || !dfa.step ||
      dfa.initial >= dfa.num_states)
    throw Error(ErrorKind::usage, "build_product: malformed DFA view");
  for (const auto& p : dfa.props)
    if (p.var >= game.num_vars)
      throw Error(ErrorKind::usage, "build_product: proposition '" + p.name + "' out of range");
  const std::uint32_t nz = dfa.num_states;
  const std::size_t np = dfa.props.size();

  // Label ids per game state, computed on first use; DFA steps cached per (label, z).
  constexpr std::uint32_t kUnknown = 0xffffffffu;
  std::vector<std::uint32_t> label_id(g.num_states(), kUnknown);
  std::unordered_map<std::string, std::uint32_t> label_index;
  std::vector<std::string> labels;
  std::vector<std::uint32_t> step_cache;  // labels.size() * nz entries
  std::unique_ptr<bool[]> letter(new bool[np ? np : 1]);
  std::string key(np, '0');
  auto label_of_state = [&](std::uint32_t s) {
    if (label_id[s] != kUnknown) return label_id[s];
    const auto v = game.values(s);
    for (std::size_t i = 0; i < np; ++i) key[i] = holds(dfa.props[i], v) ? '1' : '0';
    auto [it, fresh] = label_index.emplace(key, static_cast<std::uint32_t>(labels.size()));
    if (fresh) {
      labels.push_back(key);
      step_cache.resize(step_cache.size() + nz, kUnknown);
    }
    return label_id[s] = it->second;
  };
  auto dfa_step = [&](std::uint32_t z, std::uint32_t lbl) {
    std::uint32_t& c = step_cache[std::size_t(lbl) * nz + z];
    if (c == kUnknown) {
      for (std::size_t i = 0; i < np; ++i) letter[i] = labels[lbl][i] == '1';
      c = dfa.step(z, std::span<const bool>(letter.get(), np));
      if (c >= nz) throw Error(ErrorKind::internal, "DFA step out of range");
    }
    return c;
  };

  ProductGame prod;
  GameGraph& product = prod.graph;
  // (s, z) -> product id: a dense table when |S|·|Z| is moderate, else a hash index.
  const std::uint64_t pairs = std::uint64_t(g.num_states()) * nz;
  const bool dense = pairs <= options.dense_product_limit;
  std::vector<std::uint32_t> dense_index(dense ? pairs : 0, kUnknown);
  KeyIndex index;
  auto intern = [&](std::uint32_t s, std::uint32_t z) {
    const std::uint64_t pair_key = std::uint64_t(s) * nz + z;
    const std::uint32_t next = static_cast<std::uint32_t>(prod.game_state.size());
    std::uint32_t id = next;
    bool fresh = true;
    if (dense) {
      std::uint32_t& slot = dense_index[pair_key];
      if (slot == kUnknown)
        slot = next;
      else
        id = slot, fresh = false;
    } else {
      std::tie(id, fresh) = index.intern(pair_key, next);
    }
    if (fresh) {
      prod.game_state.push_back(s);
      prod.dfa_state.push_back(z);
      prod.accepting.push_back(dfa.accepting[z] ? 1 : 0);
      if (options.max_states != 0 && prod.game_state.size() > options.max_states)
        throw Error(ErrorKind::memory_limit,
                    "product exceeded " + std::to_string(options.max_states) + " states");
    }
    return id;
  };
  if (options.progress) options.progress->phase("product");
  product.initial = intern(g.initial, dfa.initial);
  for (std::uint32_t p = 0; p < prod.game_state.size(); ++p) {
    // The clock every 64 states: one state of a large world can take a millisecond
    // (hundreds of operators), so 1024 overshot --timeout by seconds.
    if ((p & 63u) == 0) options.deadline.check("product construction");
    if ((p & 1023u) == 0) {
      if (options.progress) options.progress->step(p, 0);
      if (product.resp_target.size() > 0xf0000000ull)
        throw Error(ErrorKind::memory_limit, "too many product edges for 32-bit indices");
    }
    product.choice_begin.push_back(static_cast<std::uint32_t>(product.choice_op.size()));
    if (prod.accepting[p]) continue;  // accepting product states are terminal
    const std::uint32_t s = prod.game_state[p], z = prod.dfa_state[p];
    for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c) {
      product.choice_op.push_back(g.choice_op[c]);
      product.choice_cost.push_back(g.choice_cost[c]);
      product.resp_begin.push_back(static_cast<std::uint32_t>(product.resp_target.size()));
      for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
        const std::uint32_t s2 = g.resp_target[r];
        const std::uint32_t z2 = dfa_step(z, label_of_state(s2));
        product.resp_target.push_back(intern(s2, z2));
        product.resp_op.push_back(g.resp_op[r]);
      }
    }
  }
  product.choice_begin.push_back(static_cast<std::uint32_t>(product.choice_op.size()));
  product.resp_begin.push_back(static_cast<std::uint32_t>(product.resp_target.size()));
  return prod;
}

}  // namespace quasar::game
