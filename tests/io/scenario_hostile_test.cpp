// Hostile scenario JSON: deep nesting is a located input error found before the JSON
// library builds the value (no recursion on attacker-controlled depth).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "common/limits.hpp"
#include "io/scenario.hpp"

namespace {

void expect_input_error(const std::string& text, const std::string& fragment, int line,
                        int column) {
  try {
    quasar::io::parse_scenario(text, "", "s.json");
    ADD_FAILURE() << "no error";
  } catch (const quasar::Error& e) {
    EXPECT_EQ(e.kind(), quasar::ErrorKind::input) << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    ASSERT_TRUE(e.location().has_value());
    EXPECT_EQ(e.location()->file, "s.json");
    EXPECT_EQ(e.location()->line, line) << e.what();
    EXPECT_EQ(e.location()->column, column) << e.what();
  }
}

TEST(ScenarioHostile, DeepNestingIsALocatedError) {
  expect_input_error(std::string(1'000'000, '['), "JSON nested deeper than 32 levels", 1, 33);
  std::string obj = "{\n \"name\": \"[[[[ in a string do not count\",\n \"expect\": ";
  for (int i = 0; i < 40; ++i) obj += "{\"a\":";
  expect_input_error(obj, "nested deeper", 3, 12 + 5 * 31);
  // At the limit the JSON library decides (here: an unknown key, not a depth error).
  std::string ok = "{\"x\": " + std::string(31, '[') + std::string(31, ']') + "}";
  try {
    quasar::io::parse_scenario(ok, "", "s.json");
    ADD_FAILURE() << "no error";
  } catch (const quasar::Error& e) {
    EXPECT_NE(e.message().find("unknown scenario key \"x\""), std::string::npos) << e.what();
  }
}

// Aliases: a keyword name or a name twice (ignoring case) is an input error of the file.
TEST(ScenarioHostile, BadAliases) {
  const std::string head = R"js({"problem": "p.pddl", "task": "F(a)", "aliases": )js";
  const std::vector<std::pair<std::string, std::string>> rows = {
      {R"js({"true": "on(b0,l1)"})js", "alias name 'true' is an LTLf keyword"},
      {R"js({"GF": "on(b0,l1)"})js", "alias name 'GF' is an LTLf keyword"},
      {R"js({"p01": "on(b0,l1)", "P01": "on(b0,l2)"})js", "is defined twice"}};
  for (const auto& [aliases, fragment] : rows) {
    SCOPED_TRACE(aliases);
    try {
      quasar::io::parse_scenario(head + aliases + "}", "", "s.json");
      ADD_FAILURE() << "no error";
    } catch (const quasar::Error& e) {
      EXPECT_EQ(e.kind(), quasar::ErrorKind::input) << e.what();
      EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
      ASSERT_TRUE(e.location().has_value());
      EXPECT_EQ(e.location()->file, "s.json");
    }
  }
  auto sc = quasar::io::parse_scenario(head + R"js({"P01": "on(b0,l1)"}})js", "", "s.json");
  EXPECT_EQ(sc.aliases.at("p01"), "on(b0,l1)");
}

// Issue 20: nested keys are checked (with "did you mean"), a key twice is an error at the
// second one, alias names must be words, "domain" must not be empty, weights and budgets
// must be in range. Each at file:line:column.
TEST(ScenarioHostile, KeysNamesAndRanges) {
  const std::string head = "{\"problem\": \"p.pddl\", \"task\": \"F(a)\",\n";
  struct Row {
    std::string tail, fragment;
    int line, column;
  };
  const std::vector<Row> rows = {
      {R"js( "human": {"prefix": ["h"]}})js",
       "unknown scenario key \"human.prefix\" (did you mean \"prefixes\"?)", 2, 12},
      {R"js( "alias": {}})js", "unknown scenario key \"alias\" (did you mean \"aliases\"?)", 2, 2},
      {R"js( "expect": {"iteration": 3}})js",
       "unknown scenario key \"expect.iteration\" (did you mean \"iterations\"?)", 2, 13},
      {R"js( "task": "F(b)"})js", "duplicate key \"task\"", 2, 2},
      {R"js( "human": {"names": [], "names": []}})js", "duplicate key \"human.names\"", 2, 25},
      {R"js( "set": {"w": 1, "\u0077": 2}})js", "duplicate key \"set.w\"", 2, 18},
      {R"js( "domain": ""})js", "\"domain\" is empty", 2, 2},
      {R"js( "weight": 18014398509481984})js", "must be an integer in [1, 2^53]", 2, 2},
      {R"js( "weight": 0})js", "must be an integer in [1, 2^53]", 2, 2},
  };
  for (const auto& r : rows) expect_input_error(head + r.tail, r.fragment, r.line, r.column);
  // Alias names: the file is named (the alias table has no positions of its own).
  for (const char* name : {"", "a b", "x\\ty"}) {
    SCOPED_TRACE(name);
    try {
      quasar::io::parse_scenario(head + " \"aliases\": {\"" + name + "\": \"on(b0,l1)\"}}", "",
                                 "s.json");
      ADD_FAILURE() << "no error";
    } catch (const quasar::Error& e) {
      EXPECT_NE(e.message().find("must be a non-empty word"), std::string::npos) << e.what();
    }
  }
  // Budgets above the engines' limit (2^31 - 1) are refused, never saturated.
  try {
    quasar::io::parse_scenario(head + " \"budget\": 9223372036854775807}", "", "s.json");
    ADD_FAILURE() << "no error";
  } catch (const quasar::Error& e) {
    EXPECT_NE(e.message().find("\"budget\" must be an integer from 0 to 2147483647"),
              std::string::npos)
        << e.what();
  }
  // A budget and a factor: the one budget-or-factor check, in the file's words, the file named.
  try {
    quasar::io::parse_scenario(head + " \"budget\": 20, \"reg_factor\": 1.5}", "", "s.json");
    ADD_FAILURE() << "no error";
  } catch (const quasar::Error& e) {
    EXPECT_EQ(e.kind(), quasar::ErrorKind::input);
    EXPECT_EQ(e.message(), "give \"budget\" or \"reg_factor\", not both");
    EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
  }
  // Equal keys in different objects are fine; 2^53 itself is a valid weight.
  const auto sc = quasar::io::parse_scenario(
      head + R"js( "weight": 9007199254740992, "human": {"names": ["a"]}, "set": {"names": 1}})js",
      "", "s.json");
  EXPECT_EQ(*sc.weight, 9007199254740992.0);
  EXPECT_EQ(sc.human_names, std::vector<std::string>{"a"});
}

// One reading of a time limit (every subcommand and the Python module).
TEST(ScenarioHostile, TimeoutParsing) {
  using quasar::parse_timeout;
  EXPECT_EQ(parse_timeout("0.5", "--timeout"), 0.5);
  EXPECT_EQ(parse_timeout("1e10", "--timeout"), quasar::kMaxTimeoutSeconds);
  EXPECT_EQ(parse_timeout("9223372036854775807", "--timeout"), quasar::kMaxTimeoutSeconds);
  EXPECT_EQ(parse_timeout("1e400", "--timeout"), quasar::kMaxTimeoutSeconds);
  for (const char* bad : {"nan", "inf", "-inf", "0", "-1", "", "1s", " "}) {
    SCOPED_TRACE(bad);
    try {
      parse_timeout(bad, "--timeout");
      ADD_FAILURE() << "accepted";
    } catch (const quasar::Error& e) {
      EXPECT_EQ(e.kind(), quasar::ErrorKind::usage);
      EXPECT_EQ(e.message().rfind("--timeout must be", 0), 0u) << e.what();
    }
  }
  // A clamped deadline lies in the future (1e19 s used to overflow into the past).
  EXPECT_FALSE(quasar::Deadline::after_seconds(1e19).expired());
  EXPECT_FALSE(quasar::Deadline::after_seconds(quasar::checked_timeout(1e300, "t")).expired());
}

}  // namespace
