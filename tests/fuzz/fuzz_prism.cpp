// libFuzzer target: the PRISM-games exporter over adversarial action and object names, costs,
// game shapes and header text. The input builds a small product game directly (up to 8
// states, 6 operators with fuzzed names and args); the model text is then read back by the
// tests' independent evaluator (tests/io/prism_eval.hpp). Asserted (abort on failure):
// the text parses (so no header byte escaped its comment), labels are injective — one
// label per (operator, cost), one operator per label, never an export loop label — every
// reward is its choice's cost, and every state's value equals a value iteration run here
// on the product graph itself.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "common/error.hpp"
#include "game/arena.hpp"
#include "game/explicit_game.hpp"
#include "io/prism.hpp"
#include "prism_eval.hpp"

namespace {

namespace pe = quasar_test::prism;

struct Reader {
  const std::uint8_t* p;
  std::size_t n, at = 0;
  std::uint8_t byte() { return at < n ? p[at++] : 0; }
  std::string text(std::size_t max) {
    const std::size_t len = byte() % (max + 1);
    std::string s;
    for (std::size_t i = 0; i < len && at < n; ++i) s += static_cast<char>(p[at++]);
    return s;
  }
};

[[noreturn]] void bug(const std::string& why, const std::string& model) {
  std::fprintf(stderr, "fuzz_prism: %s\n%s\n", why.c_str(), model.c_str());
  std::abort();
}

/// Min-max cost to reach an accepting state on the product graph, from above.
std::vector<std::int64_t> product_values(const quasar::game::ProductGame& pg) {
  const auto& g = pg.graph;
  std::vector<std::int64_t> v(g.num_states(), pe::kInf);
  for (std::uint32_t p = 0; p < g.num_states(); ++p)
    if (pg.accepting[p]) v[p] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::uint32_t p = 0; p < g.num_states(); ++p) {
      if (pg.accepting[p]) continue;
      std::int64_t best = pe::kInf;
      for (std::uint32_t c = g.choice_begin[p]; c < g.choice_begin[p + 1]; ++c) {
        std::int64_t worst = 0;
        for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r)
          worst = std::max(worst, v[g.resp_target[r]]);
        if (worst != pe::kInf) best = std::min(best, worst + g.choice_cost[c]);
      }
      if (best < v[p]) {
        v[p] = best;
        changed = true;
      }
    }
  }
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  quasar::game::Arena arena;
  const std::uint32_t num_ops = 1 + in.byte() % 6;
  for (std::uint32_t k = 0; k < num_ops; ++k) {
    quasar::pddl::Operator op;
    op.name = in.text(8);
    for (std::uint8_t a = in.byte() % 3; a > 0; --a) op.args.push_back(in.text(4));
    op.cost = in.byte() % 5;
    arena.task.operators.push_back(op);
  }
  quasar::game::ProductGame pg;
  auto& g = pg.graph;
  const std::uint32_t n = 1 + in.byte() % 8;
  g.choice_begin.push_back(0);
  g.resp_begin.push_back(0);
  for (std::uint32_t p = 0; p < n; ++p) {
    pg.accepting.push_back(in.byte() % 4 == 0);
    for (std::uint8_t c = in.byte() % 4; c > 0; --c) {
      const std::uint32_t op = in.byte() % num_ops;
      g.choice_op.push_back(op);
      // Mostly the operator's cost; sometimes another one (a second label for it).
      g.choice_cost.push_back(in.byte() % 8 == 0 ? 7 : arena.task.operators[op].cost);
      for (std::uint8_t r = 1 + in.byte() % 3; r > 0; --r) {
        g.resp_target.push_back(in.byte() % n);
        const std::uint8_t h = in.byte();
        g.resp_op.push_back(h % 3 == 0 ? quasar::game::kNoMove : h % num_ops);
      }
      g.resp_begin.push_back(static_cast<std::uint32_t>(g.resp_target.size()));
    }
    g.choice_begin.push_back(static_cast<std::uint32_t>(g.choice_op.size()));
  }
  pg.game_state.assign(n, 0);
  pg.dfa_state.assign(n, 0);
  const std::string header = in.text(40) + "\n" + in.text(40);
  std::string model;
  try {
    model = quasar::io::prism_model(arena, pg, header);
  } catch (const quasar::Error&) {
    return 0;
  }
  pe::Model m;
  try {
    m = pe::parse(model);
  } catch (const std::exception& e) {
    bug(std::string("the model does not parse: ") + e.what(), model);
  }
  std::vector<std::int64_t> id(n);
  std::int64_t next = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (std::uint32_t p = 0; p < n; ++p)
      if (bool(pg.accepting[p]) == (pass == 1)) id[p] = next++;
  std::map<std::string, std::pair<std::uint32_t, std::int64_t>> robot;
  std::map<std::pair<std::uint32_t, std::int64_t>, std::string> robot_back;
  for (const auto& cmd : m.commands) {
    const bool loop = cmd.label == "r_done" || cmd.label == "r_stuck" || cmd.label == "h_pass";
    if (m.owner.at(cmd.label) != "robot" || !cmd.update.count("c")) {
      if (m.owner.at(cmd.label) == "robot" && !loop) bug("a loop with an action label", model);
      continue;
    }
    if (loop) bug("an action labelled as an export loop: " + cmd.label, model);
    const auto k = static_cast<std::size_t>(cmd.update.at("c"));
    const auto key = std::make_pair(g.choice_op.at(k), g.choice_cost.at(k));
    if (robot.emplace(cmd.label, key).first->second != key)
      bug("label collision: " + cmd.label, model);
    if (robot_back.emplace(key, cmd.label).first->second != cmd.label)
      bug("two labels for one operator and cost", model);
    const auto rw = m.reward.count(cmd.label) ? m.reward.at(cmd.label) : 0;
    if (rw != g.choice_cost[k]) bug("wrong reward on " + cmd.label, model);
  }
  const pe::Solved solved = pe::solve(m);
  const auto want = product_values(pg);
  for (std::uint32_t p = 0; p < n; ++p)
    if (solved.value.at(static_cast<std::size_t>(id[p])).at(static_cast<std::size_t>(m.c_max)) !=
        want[p])
      bug("value of product state " + std::to_string(p) + " differs", model);
  return 0;
}
