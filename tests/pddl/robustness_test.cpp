// Mutated inputs (deterministic pseudo-random edits of a real domain and problem) must either
// translate or throw quasar::Error with a position — never crash or throw anything else.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "pddl/pddl.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PddlRobustness, MutatedInputsFailCleanly) {
  const std::string dir =
      std::string(QUASAR_SHARED_DIR) + "/reference/pddl/tests/test_regret_synthesis/";
  const std::string dom = slurp(dir + "domain.pddl"), prob = slurp(dir + "problem_1.pddl");
  ASSERT_FALSE(dom.empty());
  std::uint64_t rng = 12345;
  auto next = [&] {
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
  };
  const std::string alphabet = "()?- ;\nabz09=";
  int ok = 0, errors = 0;
  for (int i = 0; i < 400; ++i) {
    std::string d = dom, p = prob;
    std::string& target = (i % 3 == 0) ? p : d;
    int edits = 1 + static_cast<int>(next() % 3);
    for (int k = 0; k < edits; ++k) {
      std::size_t at = next() % target.size();
      switch (next() % 3) {
        case 0:
          target.erase(at, 1 + next() % 4);
          break;
        case 1:
          target.insert(at, 1, alphabet[next() % alphabet.size()]);
          break;
        default:
          target[at] = alphabet[next() % alphabet.size()];
          break;
      }
    }
    try {
      quasar::pddl::translate_text(d, p, {}, "d.pddl", "p.pddl");
      ++ok;
    } catch (const quasar::Error& e) {
      ++errors;
      EXPECT_EQ(e.kind(), quasar::ErrorKind::input) << e.what();
      EXPECT_TRUE(e.location().has_value()) << e.what();
    }
  }
  EXPECT_GT(errors, 100);  // most random edits break something
  EXPECT_GT(ok, 0);        // some hit comments or whitespace
}

}  // namespace
