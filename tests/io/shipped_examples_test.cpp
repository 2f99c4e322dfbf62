// The shipped examples are quiet: every example scenario's problem names its domain (or a
// name the domain declares with `; quasar-also-named:`), so no run of a shipped example, and
// not `make demo`, prints the name-mismatch warning (issue 20).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "common/files.hpp"
#include "io/scenario.hpp"
#include "pddl/ast.hpp"

namespace {

namespace fs = std::filesystem;

TEST(ShippedExamples, ProblemsNameTheirDomain) {
  int checked = 0;
  for (const auto& e :
       fs::recursive_directory_iterator(std::string(QUASAR_SOURCE_DIR) + "/examples")) {
    if (e.path().extension() != ".json") continue;
    const auto j = nlohmann::json::parse(quasar::read_text_file(e.path().string()), nullptr, false);
    if (!j.is_object() || !j.contains("problem")) continue;  // not a scenario
    const quasar::io::Scenario sc = quasar::io::load_scenario(e.path().string());
    const auto d = quasar::pddl::detail::parse_domain(quasar::read_text_file(sc.domain), sc.domain);
    const auto p =
        quasar::pddl::detail::parse_problem(quasar::read_text_file(sc.problem), sc.problem, d);
    const bool ok =
        p.domain_name.empty() || p.domain_name == d.name ||
        std::find(d.also_named.begin(), d.also_named.end(), p.domain_name) != d.also_named.end();
    EXPECT_TRUE(ok) << e.path() << ": problem names domain '" << p.domain_name << "', domain is '"
                    << d.name << "'";
    ++checked;
  }
  EXPECT_GE(checked, 50);  // 55 scenarios today: the walk found them
}

}  // namespace
