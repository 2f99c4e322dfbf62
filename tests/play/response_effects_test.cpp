// play::response_effects: which human responses matter (raise the value over passing).
#include <gtest/gtest.h>

#include "play/play.hpp"

namespace {

using quasar::dd::kInf;
using quasar::game::kNoMove;
using quasar::play::HumanOption;

TEST(ResponseEffects, AgainstThePass) {
  const std::vector<HumanOption> r{
      {kNoMove, {}, 5}, {3, {}, 9}, {4, {}, 5}, {7, {}, kInf}, {8, {}, 2}};
  const auto fx = quasar::play::response_effects(r);
  ASSERT_EQ(fx.size(), 5u);
  EXPECT_FALSE(fx[0].matters);
  EXPECT_TRUE(fx[1].matters);
  EXPECT_EQ(fx[1].by, 4);
  EXPECT_FALSE(fx[2].matters);
  EXPECT_TRUE(fx[3].matters);
  EXPECT_EQ(fx[3].by, kInf);
  EXPECT_FALSE(fx[4].matters);  // helping the robot does not raise its worst case
}

TEST(ResponseEffects, WithoutAPassAgainstTheLowest) {
  const std::vector<HumanOption> r{{3, {}, 7}, {4, {}, 4}};
  const auto fx = quasar::play::response_effects(r);
  EXPECT_TRUE(fx[0].matters);
  EXPECT_EQ(fx[0].by, 3);
  EXPECT_FALSE(fx[1].matters);
  EXPECT_TRUE(quasar::play::response_effects({}).empty());
}

}  // namespace
