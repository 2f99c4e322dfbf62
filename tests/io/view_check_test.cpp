// quasar view's input checks (src/io/view_check.cpp): ill-typed keys of play, strategy and
// counter-strategy files are errors naming the file and the key (they were raw
// "[json.exception.type_error.30x]" before), and everything the page's script reads has
// the type it reads it as (a page of an accepted file never throws in the browser).
#include "io/view_check.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "common/error.hpp"
#include "io/play_record.hpp"

namespace {

using nlohmann::json;
using quasar::io::check_view_input;
using quasar::io::ViewInput;

json generic_play() {
  json st{{"atoms", {"p"}}, {"dfa", 0}, {"accepting", false}, {"value", 3}};
  json after = st;
  after["accepting"] = true;
  after["value"] = 0;
  return json{
      {"format", "quasar-play"},
      {"version", 1},
      {"scenario", "s"},
      {"task", "F(q)"},
      {"objective", "minmax"},
      {"regret", false},
      {"world", {{"kind", "generic"}}},
      {"initial_value", 3},
      {"initial", st},
      {"steps",
       {{{"index", 1},
         {"robot", {{"name", "go()"}, {"action", "go"}, {"args", json::array()}, {"cost", 3}}},
         {"human", "pass"},
         {"cost", 3},
         {"cost_so_far", 3},
         {"optimal", {"go()"}},
         {"after", after}}}},
      {"finished", true},
      {"end", "task completed"},
      {"total_cost", 3}};
}

json manipulation_play() {
  json j = generic_play();
  j["world"] = {{"kind", "manipulation"},
                {"locations", {{{"name", "l0"}, {"region", "robot"}}}},
                {"boxes", {{{"name", "b0"}, {"label", "A"}}}}};
  for (json* s : {&j["initial"], &j["steps"][0]["after"]}) {
    (*s)["boxes"] = {{"b0", "l0"}};
    (*s)["robot"] = {{"at", "l0"}, {"holding", nullptr}, {"heading_to", nullptr}};
  }
  return j;
}

json strategy() {
  json s0{{"id", 0},
          {"atoms", {"p"}},
          {"vars", {{"v", "a"}}},
          {"dfa", 0},
          {"accepting", false},
          {"value", 1},
          {"action", {{"name", "go"}, {"args", {"x"}}}},
          {"optimal", {"go(x)"}},
          {"successors", {{{"human", "pass"}, {"to", 1}}}}};
  json s1{{"id", 1},           {"atoms", json::array()},   {"vars", json::object()},
          {"dfa", 1},          {"accepting", true},        {"value", 0},
          {"action", nullptr}, {"optimal", json::array()}, {"successors", json::array()}};
  return json{
      {"format", "quasar-strategy/1"},        {"objective", "minmax"}, {"initial_value", 1},
      {"tie_break", "lowest operator index"}, {"states", {s0, s1}},    {"truncated", false}};
}

/// The message of the error check_view_input raises on j ("" when it accepts j).
std::string error_of(const json& j) {
  try {
    check_view_input(j, "in.json");
  } catch (const quasar::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("in.json", 0), 0u) << e.what();  // names the file
    return e.message();
  }
  return "";
}

TEST(ViewCheck, WrittenShapesAreAccepted) {
  EXPECT_EQ(check_view_input(generic_play(), "p"), ViewInput::play);
  EXPECT_EQ(check_view_input(manipulation_play(), "p"), ViewInput::play);
  EXPECT_EQ(check_view_input(strategy(), "s"), ViewInput::strategy);
  json c{{"format", "quasar-counter-strategy/1"}, {"witness_play", manipulation_play()}};
  EXPECT_EQ(check_view_input(c, "c"), ViewInput::counter_strategy);
}

TEST(ViewCheck, IllTypedPlayKeysNameTheKey) {
  struct Case {
    const char* what;
    json::json_pointer at;
    json value;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"end list", json::json_pointer("/end"), {1}, "\"end\": must be a string (got [1])"},
      {"objective null", json::json_pointer("/objective"), nullptr,
       "\"objective\": must be a string (got null)"},
      {"play_regret text", json::json_pointer("/play_regret"), "x",
       "\"play_regret\": must be an integer or null (got \"x\")"},
      {"play_regret 1.5", json::json_pointer("/play_regret"), 1.5,
       "\"play_regret\": must be an integer or null (got 1.5)"},
      {"steps [{}]", json::json_pointer("/steps"), json::array({json::object()}),
       "\"steps\"[0]: missing \"robot\" (got {})"},
      {"initial null", json::json_pointer("/initial"), nullptr,
       "\"initial\": must be an object (got null)"},
      {"version 2", json::json_pointer("/version"), 2,
       "\"version\": must be 1 (the version this quasar reads) (got 2)"},
      {"human number", json::json_pointer("/steps/0/human"), 7,
       "\"steps\"[0].\"human\": must be \"pass\" or an object (got 7)"},
      {"optimal text", json::json_pointer("/steps/0/optimal"), "go",
       "\"steps\"[0].\"optimal\": must be a list (got \"go\")"},
  };
  for (const auto& c : cases) {
    json j = generic_play();
    j[c.at] = c.value;
    EXPECT_EQ(error_of(j), c.message) << c.what;
  }
  // 2^70 is read as a floating-point number, 2^63 as an unsigned one: neither is shown
  // exactly by the page (it used to show -9223372036854775808).
  json big = generic_play();
  big["play_regret"] = json::parse("1180591620717411303424");
  EXPECT_NE(error_of(big).find("\"play_regret\": must be an integer or null"), std::string::npos);
  big["play_regret"] = json::parse("9223372036854775808");
  EXPECT_NE(error_of(big).find("of at most 2^53 in magnitude"), std::string::npos);
  json no_version = generic_play();
  no_version.erase("version");
  EXPECT_EQ(error_of(no_version),
            "the file: missing \"version\" (got " + no_version.dump().substr(0, 57) + "...)");
}

TEST(ViewCheck, ManipulationWorldNeedsItsKeys) {
  json j = manipulation_play();
  j["world"].erase("boxes");
  EXPECT_EQ(error_of(j).substr(0, 29), "\"world\": missing \"boxes\" (got");
  j = manipulation_play();
  j["steps"][0]["after"].erase("robot");
  EXPECT_EQ(error_of(j).substr(0, 45), "\"steps\"[0].\"after\": missing \"robot\" (got {\"ac");
  j = manipulation_play();
  j["steps"][0]["human"] = {{"name", "h()"}, {"moves", {nullptr}}};
  EXPECT_EQ(error_of(j), "\"steps\"[0].\"human\".\"moves\"[0]: must be an object (got null)");
  j = manipulation_play();
  j["initial"]["boxes"]["b0"] = 3;
  EXPECT_EQ(error_of(j), "\"initial\".\"boxes\".\"b0\": must be a string (got 3)");
}

TEST(ViewCheck, StrategyIdsAndSuccessors) {
  json j = strategy();
  j["states"][0]["successors"][0]["to"] = 5;
  EXPECT_EQ(error_of(j),
            "\"states\"[0].\"successors\"[0].\"to\": names no state of the file (a "
            "dangling successor) (got 5)");
  j = strategy();
  j["states"][1]["id"] = {{"x", 1}};
  EXPECT_EQ(error_of(j), "\"states\"[1].\"id\": must be an integer (got {\"x\":1})");
  j = strategy();
  j["states"][1]["id"] = 0;
  EXPECT_EQ(error_of(j), "\"states\"[1].\"id\": is the id of an earlier state too (got 0)");
  j = strategy();
  j["states"][0].erase("vars");
  EXPECT_NE(error_of(j).find("\"states\"[0]: missing \"vars\""), std::string::npos);
  j = strategy();
  j["states"][0]["accepting"] = "no";
  EXPECT_EQ(error_of(j), "\"states\"[0].\"accepting\": must be true or false (got \"no\")");
  j = strategy();
  j["states"][0]["successors"][0] = 1;
  EXPECT_EQ(error_of(j), "\"states\"[0].\"successors\"[0]: must be an object (got 1)");
  j = strategy();
  j["states"][0]["action"]["args"] = "x";
  EXPECT_EQ(error_of(j), "\"states\"[0].\"action\".\"args\": must be a list (got \"x\")");
  // "format" decides: a strategy without it (or with another one) is not read.
  j = strategy();
  j.erase("format");
  EXPECT_EQ(error_of(j).substr(0, 17), "no \"format\" key: ");
  j["format"] = "quasar-strategy/2";
  EXPECT_EQ(error_of(j).substr(0, 40), "unknown \"format\" \"quasar-strategy/2\": vi");
}

TEST(ViewCheck, CounterStrategyWitnessIsChecked) {
  json c{{"format", "quasar-counter-strategy/1"}, {"witness_play", manipulation_play()}};
  c["witness_play"]["explanation"] = {{"dead_step", "x"}, {"moves_that_matter", json::array()}};
  EXPECT_EQ(
      error_of(c),
      "\"witness_play\": \"explanation\".\"dead_step\": must be an integer or null (got \"x\")");
  c["witness_play"] = 1;
  EXPECT_EQ(error_of(c), "\"witness_play\": must be an object (got 1)");
}

// The page shows play_regret as written (1.5 was shown as 1): only integers pass the check,
// and the page prints the number's JSON text.
TEST(ViewCheck, PageShowsThePlayRegretExactly) {
  json j = generic_play();
  j["regret"] = false;
  j["play_regret"] = 9007199254740992;  // 2^53
  const std::string page = quasar::io::play_html(j);
  EXPECT_NE(page.find("<b id=\"play-regret\">9007199254740992</b>"), std::string::npos);
}

}  // namespace
