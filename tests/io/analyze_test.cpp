// What-if sweeps (io/analyze.hpp): every point equals an independent solve of the modified
// scenario on another engine (min budget and cooperative value: the symbolic engine;
// regret: the explicit reference pipeline, where the sweep uses the fast algorithm).
#include "io/analyze.hpp"

#include <gtest/gtest.h>

#include "io/pipeline.hpp"

namespace {

namespace io = quasar::io;
using quasar::synth::Objective;

io::Scenario scenario(const std::string& rel) {
  return io::load_scenario(std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel);
}

quasar::dd::Value independent(io::Scenario sc, Objective obj, std::optional<std::uint32_t> k) {
  sc.objective = obj;
  sc.human_bound = k;
  sc.engine = quasar::synth::Engine::symbolic;
  sc.algorithm = io::Algorithm::vi;
  io::RunOptions ro;
  ro.verify = true;
  return io::run_pipeline(sc, ro)->solution->initial_value();
}

quasar::dd::Value independent_regret(io::Scenario sc, std::int64_t budget) {
  sc.objective = Objective::regret;
  sc.engine = quasar::synth::Engine::explicit_state;
  sc.algorithm = io::Algorithm::vi;
  sc.budget = budget;
  sc.reg_factor.clear();
  io::RunOptions ro;
  ro.verify = true;
  const auto r = io::run_pipeline(sc, ro);
  EXPECT_TRUE(r->regret_check && r->regret_check->ok);
  return r->regret->report().regret;
}

void check(const std::string& rel, std::uint32_t max_k) {
  SCOPED_TRACE(rel);
  const io::Scenario sc = scenario(rel);
  io::AnalyzeOptions o;
  o.max_human_bound = max_k;
  const io::Analysis a = io::analyze(sc, o);
  ASSERT_FALSE(a.by_human_bound.empty());
  for (std::size_t i = 0; i < a.by_human_bound.size(); ++i) {
    const auto& p = a.by_human_bound[i];
    EXPECT_EQ(p.human_bound, i);
    EXPECT_EQ(p.min_budget, independent(sc, Objective::minmax, p.human_bound)) << "K " << i;
    EXPECT_EQ(p.coop_value, independent(sc, Objective::coop, p.human_bound)) << "K " << i;
  }
  // It stops only at max_k, right after the first lost K, or when the values stopped
  // changing — and then every larger K solves to the same values.
  const auto& last = a.by_human_bound.back();
  EXPECT_TRUE(last.human_bound == max_k || last.min_budget == quasar::dd::kInf || a.bound_stable);
  if (a.bound_stable)
    for (std::uint32_t k = last.human_bound + 1; k <= max_k; ++k) {
      EXPECT_EQ(last.min_budget, independent(sc, Objective::minmax, k)) << "K " << k;
      EXPECT_EQ(last.coop_value, independent(sc, Objective::coop, k)) << "K " << k;
    }
  for (std::size_t i = 0; i + 1 < a.by_human_bound.size(); ++i)
    EXPECT_NE(a.by_human_bound[i].min_budget, quasar::dd::kInf);
  EXPECT_EQ(a.min_budget, independent(sc, Objective::minmax, sc.human_bound));
  if (a.min_budget != quasar::dd::kInf) {
    ASSERT_FALSE(a.by_budget.empty());
    EXPECT_EQ(a.by_budget.front().budget, a.min_budget);
    for (const auto& p : a.by_budget)
      EXPECT_EQ(p.regret, independent_regret(sc, p.budget)) << "B " << p.budget;
  } else {
    EXPECT_TRUE(a.by_budget.empty());
  }
  ASSERT_FALSE(a.by_goal.empty());
  EXPECT_EQ(a.by_goal.back().goal, sc.task);
  EXPECT_EQ(a.by_goal.back().min_budget, a.min_budget);
  for (std::size_t i = 0; i + 1 < a.by_goal.size(); ++i) {
    io::Scenario g = sc;
    g.task = a.by_goal[i].goal;
    EXPECT_EQ(a.by_goal[i].min_budget, independent(g, Objective::minmax, sc.human_bound))
        << a.by_goal[i].goal;
  }
}

TEST(Analyze, EveryPointEqualsAnIndependentSolve) {
  check("tests/games/minmax-2.json", 3);
  check("explain/blockable.json", 3);
  check("explain/loop.json", 2);
#if !defined(__SANITIZE_ADDRESS__)  // about 15 s of CPU in the release build
  check("explain/blocked-order.json", 6);
  check("tests/bounded/qual-1.json", 4);  // the alternating turn model
#endif
}

TEST(Analyze, KnownValues) {
  const io::Analysis a = io::analyze(scenario("tests/games/minmax-2.json"), {4, {}});
  // §8.1 minmax-2: min budget 9 against the unbounded human; a passive human costs 5.
  ASSERT_EQ(a.by_human_bound.size(), 5u);
  EXPECT_EQ(a.by_human_bound[0].min_budget, 5);
  EXPECT_EQ(a.by_human_bound[4].min_budget, 9);
  EXPECT_EQ(a.min_budget, 9);
  EXPECT_EQ(a.default_budget, 12);  // ceil(1.25 x 9)
  const io::Analysis b = io::analyze(scenario("explain/blockable.json"), {10, {}});
  ASSERT_EQ(b.by_human_bound.size(), 2u);  // K = 1 is lost: the sweep stops
  EXPECT_EQ(b.by_human_bound[1].min_budget, quasar::dd::kInf);
  ASSERT_EQ(b.by_goal.size(), 3u);
  EXPECT_EQ(b.by_goal[0].goal, "F p00");
  EXPECT_EQ(b.by_goal[0].min_budget, 4);
  EXPECT_EQ(b.by_goal[1].min_budget, quasar::dd::kInf);
  const auto j = io::analysis_json(b);
  EXPECT_TRUE(j["by_human_bound"][1]["min_budget"].is_null());
  EXPECT_EQ(j["by_human_bound"][0]["coop_value"], 4);
  EXPECT_EQ(j["by_budget"], nlohmann::json::array());
  EXPECT_EQ(j["by_goal"][0]["goal"], "F p00");
}

}  // namespace

namespace {

TEST(Analyze, RegretScenarioWithTheFastAlgorithm) {
  // The shipped regret scenarios say "algorithm": "fast", which only regret has.
  auto sc = scenario("tests/games/minmax-2.json");
  sc.objective = Objective::regret;
  sc.algorithm = io::Algorithm::fast;
  const io::Analysis a = io::analyze(sc, {1, {}});
  ASSERT_EQ(a.by_human_bound.size(), 2u);
  EXPECT_EQ(a.by_human_bound[1].min_budget, 9);
  EXPECT_EQ(a.min_budget, 9);
  EXPECT_FALSE(a.by_budget.empty());
}

}  // namespace

namespace {

// Sharded analysis (quasar analyze --shard / --merge): for every shard count, the shards,
// each computed on its own and passed through their JSON form, merge into exactly the
// serial analysis — whichever order they come in.
void expect_shards_merge_to_serial(const std::string& rel, std::uint32_t max_k) {
  SCOPED_TRACE(rel);
  const io::Scenario sc = scenario(rel);
  const io::AnalyzeOptions o{max_k, {}};
  const nlohmann::json serial = io::analysis_json(io::analyze(sc, o));
  const std::size_t points = io::plan_analysis(sc, o).num_points();
  for (std::uint32_t n = 1; n <= points + 1; ++n) {
    std::vector<io::AnalysisShard> shards;
    std::vector<std::string> names;
    for (std::uint32_t i = n; i-- > 0;) {  // reversed: the merge does not rely on order
      const nlohmann::json j = io::shard_json(io::analyze_shard(sc, i, n, o));
      names.push_back("shard" + std::to_string(i));
      shards.push_back(io::shard_from_json(nlohmann::json::parse(j.dump()), names.back()));
    }
    EXPECT_EQ(io::analysis_json(io::merge_shards(shards, names)), serial) << n << " shards";
  }
}

TEST(AnalyzeShards, MergeEqualsTheSerialRun) {
  expect_shards_merge_to_serial("tests/games/minmax-2.json", 3);      // budget points
  expect_shards_merge_to_serial("tests/games/minmax-arch1.json", 2);  // two conjuncts
  expect_shards_merge_to_serial("explain/blockable.json", 3);         // lost: no budgets
}

TEST(AnalyzeShards, MissingRepeatedOrForeignShardsAreErrors) {
  const io::Scenario sc = scenario("tests/games/minmax-2.json");
  const io::AnalyzeOptions o{2, {}};
  const io::AnalysisShard s0 = io::analyze_shard(sc, 0, 2, o), s1 = io::analyze_shard(sc, 1, 2, o);
  const auto message = [](const std::vector<io::AnalysisShard>& shards,
                          const std::vector<std::string>& names) {
    try {
      io::merge_shards(shards, names);
    } catch (const quasar::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({s0}, {"a"}).find("shard 1/2 is missing"), std::string::npos);
  EXPECT_NE(message({s0, s0, s1}, {"a", "b", "c"}).find("b: shard 0/2 is also in a"),
            std::string::npos);
  io::Scenario other = sc;
  other.task = "F(p01)";
  const io::AnalysisShard f = io::analyze_shard(other, 1, 2, o);
  EXPECT_NE(message({s0, f}, {"a", "f"}).find("f: analysis shard of another run"),
            std::string::npos);
  EXPECT_THROW(io::analyze_shard(sc, 2, 2, o), quasar::Error);
  // A shard file with a wrong key names the file and the key.
  nlohmann::json j = io::shard_json(s0);
  j["plan"]["top_budget"] = "x";
  try {
    io::shard_from_json(j, "bad.json");
    ADD_FAILURE() << "accepted";
  } catch (const quasar::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: analysis shard: key \"top_budget\""),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(io::shard_from_json(nlohmann::json{{"format", "quasar-result/1"}}, "r.json"),
               quasar::Error);
}

}  // namespace

namespace {

// --threads: the goals and the budget points solved at once give the serial analysis.
TEST(Analyze, ThreadCountsGiveTheSameAnalysis) {
  for (const char* rel :
       {"tests/games/minmax-2.json", "tests/games/minmax-arch1.json", "explain/blockable.json"}) {
    SCOPED_TRACE(rel);
    const io::Scenario sc = scenario(rel);
    const nlohmann::json serial = io::analysis_json(io::analyze(sc, {3, {}, 1}));
    for (unsigned threads : {2u, 3u, 8u})
      EXPECT_EQ(io::analysis_json(io::analyze(sc, {3, {}, threads})), serial) << threads;
  }
}

}  // namespace
