// Hostile LTLf inputs, as a table: text -> error message fragment and column. Deep nesting
// is a located error (ParseOptions::max_depth), never a stack overflow; nothing crashes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.hpp"
#include "dd/dd.hpp"
#include "ltlf/parser.hpp"
#include "ltlf/translate.hpp"

namespace {

std::string rep(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * n);
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

struct Case {
  std::string name;
  std::string text;
  std::string fragment;
  int column;
};

TEST(LtlfHostile, EveryRowFailsAsStated) {
  const std::string deep = "nested deeper than 1000 levels";
  const std::vector<Case> cases = {
      {"parens_300k", rep("(", 300'000) + "a" + rep(")", 300'000), deep, 1001},
      {"not_100k", rep("!", 100'000) + "a", deep, 1001},
      {"finally_50k", rep("F ", 50'000) + "a", deep, 2001},
      {"until_chain_50k", rep("a U ", 50'000) + "a", deep, 0},
      {"implies_chain_50k", rep("a -> ", 50'000) + "a", deep, 0},
      {"unbalanced", "(a & b", "", 0},
      {"unterminated_quote", "F(\"on(b0,l1)", "", 0},
      {"bytes", std::string("F(\xff\xfe)", 5), "\\xff", 0},
      {"empty", "", "", 0},
      {"dangling_operator", "a &", "", 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    quasar::ltlf::FormulaStore store;
    quasar::ltlf::ParseOptions o;
    o.source_name = "task.ltlf";
    try {
      quasar::ltlf::parse(store, c.text, o);
      ADD_FAILURE() << "no error";
    } catch (const quasar::Error& e) {
      EXPECT_EQ(e.kind(), quasar::ErrorKind::input) << e.what();
      EXPECT_NE(e.message().find("LTLf syntax error"), std::string::npos) << e.what();
      EXPECT_NE(e.message().find(c.fragment), std::string::npos) << e.what();
      ASSERT_TRUE(e.location().has_value());
      EXPECT_EQ(e.location()->file, "task.ltlf");
      EXPECT_EQ(e.location()->line, 1);
      if (c.column > 0) {
        EXPECT_EQ(e.location()->column, c.column) << e.what();
      }
    }
  }
}

// Long flat formulas are not deep: they parse (and a wide conjunction translates).
TEST(LtlfHostile, WideFormulasAreFine) {
  quasar::ltlf::FormulaStore store;
  std::string wide = "F(p0";
  for (int i = 1; i < 2000; ++i) wide += " & p" + std::to_string(i % 7);
  wide += ")";
  auto f = quasar::ltlf::parse(store, wide);
  EXPECT_EQ(store.propositions(f).size(), 7u);
  quasar::dd::Manager mgr;
  auto dfa = quasar::ltlf::translate(store, f, mgr);
  EXPECT_EQ(dfa.num_states(), 2u);  // F(conjunction): waiting, done
}

}  // namespace
