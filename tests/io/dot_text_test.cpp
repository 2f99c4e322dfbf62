// DOT string literals cannot be broken out of, and the SVG inlined in a page carries no
// link, script or event handler (io/dot_text.hpp); the strategy graph of a hostile
// strategy file stays one node per state and one edge per successor.
#include "io/dot_text.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "common/error.hpp"
#include "io/play_record.hpp"

namespace {

using quasar::io::dot_string;
using quasar::io::sanitize_svg;

TEST(DotText, StringsAreFullyEscaped) {
  EXPECT_EQ(dot_string("x\\"), "\"x\\\\\"");
  EXPECT_EQ(dot_string("a\"b"), "\"a\\\"b\"");
  EXPECT_EQ(dot_string("line\nnext"), "\"line\\nnext\"");
  EXPECT_EQ(dot_string(std::string("c\r\x01\x7f"
                                   "d\0e",
                                   8)),
            "\"cde\"");
  EXPECT_EQ(dot_string("\\\"];x"), "\"\\\\\\\"];x\"");
}

TEST(DotText, SvgLosesEverythingActive) {
  const std::string svg =
      "<svg onload=\"a()\" width=\"10\"><g id=\"n0\" class=\"node\"><a "
      "xlink:href=\"javascript:b()\" "
      "xlink:title=\"t\"><text x=\"1\" OnClick='c()'>n0</text></a></g>"
      "<script type=\"text/javascript\">d()</script><SCRIPT>e()</SCRIPT>"
      "<set attributeName=\"href\" to=\"javascript:f()\"/><text>after set</text>"
      "<foreignObject><div onclick=\"g()\">h</div></foreignObject>"
      "<image href=\"javascript:i()\" width=\"1\"/><!-- a comment -->"
      "<text style=\"fill:url(JavaScript:j())\">k</text></svg>";
  const std::string out = sanitize_svg(svg);
  EXPECT_EQ(out,
            "<svg width=\"10\"><g id=\"n0\" class=\"node\"><text x=\"1\">n0</text></g>"
            "<text>after set</text><image width=\"1\"/><!-- a comment -->"
            "<text style=\"fill:url(javascript-j())\">k</text></svg>");
}

TEST(DotText, StrategyGraphOfAHostileFile) {
  nlohmann::json j = {{"format", "quasar-strategy/1"},
                      {"states",
                       {{{"id", 0},
                         {"vars", {{"v", "a\"b"}}},
                         {"dfa", 0},
                         {"value", 1},
                         {"action", {{"name", "go\\"}, {"args", {"x"}}}},
                         {"successors", {{{"human", "x\\"}, {"to", 1}}}}},
                        {{"id", 1},
                         {"vars", {{"v", "];n9 [URL=<javascript:alert(1)>]"}}},
                         {"dfa", 1},
                         {"value", 0},
                         {"accepting", true},
                         {"successors", nlohmann::json::array()}}}}};
  const std::string dot = quasar::io::strategy_json_dot(j);
  EXPECT_NE(dot.find("  n0 -> n1 [label=\"x\\\\\"];\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("[label=\"a\\\"b \\ndfa 0, value 1\\ngo\\\\(x)\"];"), std::string::npos)
      << dot;
  EXPECT_NE(dot.find("[label=\"];n9 [URL=<javascript:alert(1)>] \\ndfa 1, value 0\", "
                     "peripheries=2];"),
            std::string::npos)
      << dot;
  j["states"][0]["successors"][0]["to"] = "1 [URL=x]";
  EXPECT_THROW(quasar::io::strategy_json_dot(j), quasar::Error);
}

}  // namespace
