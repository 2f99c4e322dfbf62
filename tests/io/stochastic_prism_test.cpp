// The stochastic PRISM exports against an independent evaluator of the exported text
// (tests/io/prism_mdp_eval.hpp): on every reference world of REFERENCE-SEMANTICS.md §8.1
// with P in {0.1, 0.5, 0.9}, Rmin=? [ F "goal" ] of the mdp (language and explicit forms)
// equals quasar's expected energy, and Pmax=? [ F "goal" ] of the budget-unrolled mdp its
// probability to finish within B, within 1e-6.
#include <gtest/gtest.h>

#include <cmath>

#include "io/pipeline.hpp"
#include "io/prism_stochastic.hpp"
#include "io/scenario.hpp"
#include "tests/io/prism_mdp_eval.hpp"

namespace quasar::io {
namespace {

std::unique_ptr<RunResult> run(const std::string& name, synth::Objective o, Rational p,
                               std::optional<std::int64_t> budget = std::nullopt) {
  Scenario sc = load_scenario(std::string(QUASAR_SOURCE_DIR) + "/examples/tests/games/minmax-" +
                              name + ".json");
  sc.objective = o;
  sc.algorithm.reset();  // the stochastic objectives have one algorithm
  sc.intervention_probability = p;
  sc.budget = budget;
  RunOptions ro;
  ro.verify = false;
  return run_pipeline(sc, ro);
}

TEST(StochasticPrism, ExportsEvaluateToQuasarsValues) {
  namespace pm = quasar_test::prism_mdp;
  for (const char* w : {"1", "2", "3", "4", "arch1", "arch2"}) {
    for (const Rational& p : {Rational(1, 10), Rational(1, 2), Rational(9, 10)}) {
      SCOPED_TRACE(std::string(w) + " P=" + p.to_string());
      auto r = run(w, synth::Objective::expected, p);
      const double want = r->expected->initial_almost_sure
                              ? r->expected->value().to_double()
                              : std::numeric_limits<double>::infinity();
      const double lang = pm::rmin(pm::parse_language(prism_mdp_model(*r, std::nullopt)));
      std::map<std::string, std::string> files;
      for (auto& [k, v] : prism_explicit_files(*r)) files[k] = v;
      const double expl = pm::rmin(pm::parse_explicit(files["tra"], files["trew"], files["lab"]));
      if (std::isinf(want)) {
        EXPECT_TRUE(std::isinf(lang));
        EXPECT_TRUE(std::isinf(expl));
      } else {
        EXPECT_NEAR(lang, want, 1e-6);
        EXPECT_NEAR(expl, want, 1e-6);
      }
      for (std::int64_t b : {5, 9, 12}) {
        auto pr = run(w, synth::Objective::probability, p, b);
        const pm::Mdp m = pm::parse_language(prism_mdp_model(*r, b));
        EXPECT_NEAR(pm::pmax(m)[m.init], pr->budget_probability->value().to_double(), 1e-6)
            << "B = " << b;
      }
    }
  }
}

TEST(StochasticPrism, TheLanguageFormIsAnMdpWithExactFractions) {
  auto r = run("2", synth::Objective::expected, Rational(1, 10));
  const std::string text = prism_mdp_model(*r, std::nullopt);
  EXPECT_NE(text.find("\nmdp\n"), std::string::npos);
  EXPECT_NE(text.find("9/10:(s'="), std::string::npos);
  EXPECT_NE(text.find("Rmin=? [ F \"goal\" ]"), std::string::npos);
  EXPECT_EQ(text.find("player"), std::string::npos);
}

}  // namespace
}  // namespace quasar::io
