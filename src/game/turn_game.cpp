// Turn-based graph games (see turn_game.hpp).
#include "game/turn_game.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace quasar::game {

TurnGame make_turn_game(std::vector<std::string> names, std::vector<std::uint8_t> eve,
                        std::vector<std::uint8_t> accepting, std::uint32_t initial,
                        const std::vector<TurnEdge>& edges) {
  TurnGame g;
  const std::uint32_t n = std::uint32_t(names.size());
  if (eve.size() != n || accepting.size() != n || initial >= n)
    throw Error(ErrorKind::usage, "make_turn_game: inconsistent state arrays");
  g.names = std::move(names);
  g.eve = std::move(eve);
  g.accepting = std::move(accepting);
  g.initial = initial;
  g.edge_begin.assign(n + 1, 0);
  for (const auto& e : edges) {
    if (e.src >= n || e.dst >= n) throw Error(ErrorKind::input, "edge state out of range");
    if (e.weight < 0) throw Error(ErrorKind::input, "negative edge weight");
    ++g.edge_begin[e.src + 1];
  }
  for (std::uint32_t s = 0; s < n; ++s) g.edge_begin[s + 1] += g.edge_begin[s];
  g.edge_dst.resize(edges.size());
  g.edge_weight.resize(edges.size());
  std::vector<std::uint32_t> fill(g.edge_begin.begin(), g.edge_begin.end() - 1);
  for (const auto& e : edges) {
    const std::uint32_t i = fill[e.src]++;
    g.edge_dst[i] = e.dst;
    g.edge_weight[i] = e.weight;
  }
  return g;
}

ProductGame to_product_game(const TurnGame& game) {
  ProductGame p;
  const std::uint32_t n = game.num_states();
  // Extra robot states for the costly human edges, numbered after the game's states.
  std::vector<std::uint32_t> via(game.num_edges(), kNoMove);
  std::uint32_t next = n;
  for (std::uint32_t s = 0; s < n; ++s)
    if (!game.eve[s])
      for (std::uint32_t e = game.edge_begin[s]; e < game.edge_begin[s + 1]; ++e)
        if (game.edge_weight[e] > 0) via[e] = next++;
  auto& g = p.graph;
  g.initial = game.initial;
  g.choice_begin.push_back(0);
  g.resp_begin.push_back(0);
  auto add_choice = [&](std::uint32_t op, std::int64_t cost) {
    g.choice_op.push_back(op);
    g.choice_cost.push_back(cost);
  };
  auto add_response = [&](std::uint32_t target) {
    g.resp_target.push_back(target);
    g.resp_op.push_back(kNoMove);
  };
  for (std::uint32_t s = 0; s < n; ++s) {
    if (game.target(s)) {
      // accepting product states have no choices
    } else if (game.eve[s]) {
      for (std::uint32_t e = game.edge_begin[s]; e < game.edge_begin[s + 1]; ++e) {
        add_choice(e, game.edge_weight[e]);
        add_response(game.edge_dst[e]);
        g.resp_begin.push_back(std::uint32_t(g.resp_target.size()));
      }
    } else if (game.edge_begin[s] < game.edge_begin[s + 1]) {
      add_choice(kNoMove, 0);
      for (std::uint32_t e = game.edge_begin[s]; e < game.edge_begin[s + 1]; ++e)
        add_response(via[e] == kNoMove ? game.edge_dst[e] : via[e]);
      g.resp_begin.push_back(std::uint32_t(g.resp_target.size()));
    }
    g.choice_begin.push_back(std::uint32_t(g.choice_op.size()));
  }
  for (std::uint32_t s = 0; s < n; ++s)
    if (!game.eve[s])
      for (std::uint32_t e = game.edge_begin[s]; e < game.edge_begin[s + 1]; ++e)
        if (via[e] != kNoMove) {
          add_choice(kNoMove, game.edge_weight[e]);
          add_response(game.edge_dst[e]);
          g.resp_begin.push_back(std::uint32_t(g.resp_target.size()));
          g.choice_begin.push_back(std::uint32_t(g.choice_op.size()));
        }
  const std::uint32_t total = std::uint32_t(g.choice_begin.size() - 1);
  p.game_state.resize(total);
  p.dfa_state.assign(total, 0);
  p.accepting.assign(total, 0);
  for (std::uint32_t i = 0; i < total; ++i) p.game_state[i] = i;
  for (std::uint32_t s = 0; s < n; ++s) p.accepting[s] = game.target(s);
  return p;
}

TurnGame product_turn_game(const ProductGame& product) {
  // Written straight into the CSR arrays (no edge list to sort: on a 4 M-edge product the
  // list and its copy cost more than the admissible engine's sweeps).
  const GameGraph& g = product.graph;
  const std::uint32_t n = g.num_states();
  auto multi = [&](std::uint32_t c) { return g.resp_begin[c + 1] - g.resp_begin[c] != 1; };
  std::size_t humans = 0, edges = 0;
  for (std::uint32_t p = 0; p < n; ++p) {
    if (product.accepting[p]) continue;
    for (std::uint32_t c = g.choice_begin[p]; c < g.choice_begin[p + 1]; ++c) {
      ++edges;
      if (multi(c)) ++humans, edges += g.resp_begin[c + 1] - g.resp_begin[c];
    }
  }
  if (n + humans >= std::size_t(UINT32_MAX) || edges >= std::size_t(UINT32_MAX))
    throw Error(ErrorKind::memory_limit, "the product is too large for a turn game");
  TurnGame t;
  const std::uint32_t total = std::uint32_t(n + humans);
  t.names.reserve(total);
  for (std::uint32_t p = 0; p < n; ++p) t.names.push_back("p" + std::to_string(p));
  t.eve.assign(total, 0);
  std::fill(t.eve.begin(), t.eve.begin() + n, std::uint8_t{1});
  t.accepting.assign(total, 0);
  for (std::uint32_t p = 0; p < n; ++p) t.accepting[p] = product.accepting[p];
  t.initial = g.initial;
  t.edge_begin.reserve(std::size_t(total) + 1);
  t.edge_dst.resize(edges);
  t.edge_weight.resize(edges);
  t.edge_begin.push_back(0);
  // Robot states first (their edges in choice order), then the human states in the order
  // of their choices, each with its responses.
  std::uint32_t next_human = n, e = 0;
  for (std::uint32_t p = 0; p < n; ++p) {
    if (!product.accepting[p])
      for (std::uint32_t c = g.choice_begin[p]; c < g.choice_begin[p + 1]; ++c, ++e) {
        t.edge_dst[e] = multi(c) ? next_human++ : g.resp_target[g.resp_begin[c]];
        t.edge_weight[e] = g.choice_cost[c];
      }
    t.edge_begin.push_back(e);
  }
  for (std::uint32_t p = 0; p < n; ++p) {
    if (product.accepting[p]) continue;
    for (std::uint32_t c = g.choice_begin[p]; c < g.choice_begin[p + 1]; ++c) {
      if (!multi(c)) continue;
      t.names.push_back(t.names[p] + "c" + std::to_string(c));
      for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r, ++e) {
        t.edge_dst[e] = g.resp_target[r];
        t.edge_weight[e] = 0;
      }
      t.edge_begin.push_back(e);
    }
  }
  return t;
}

}  // namespace quasar::game
