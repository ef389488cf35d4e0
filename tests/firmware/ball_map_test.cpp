#include "firmware/core/ball_map.hpp"

#include <gtest/gtest.h>

namespace fw {
namespace {

void sight(BallMap& m, std::initializer_list<Point> seen, std::uint64_t t, bool expect_all = true) {
  m.beginFrame();
  for (const Point& p : seen) m.observe(p, 2.0f, t);
  m.endFrame(t, [&](Point) { return expect_all; });
}

TEST(BallMap, MergesRepeatedSightingsAndConfirmsAfterThree) {
  BallMap m;
  sight(m, {{1.00f, 2.00f}}, 0);
  sight(m, {{1.04f, 1.98f}}, 33000);
  EXPECT_EQ(m.size(), 1);
  EXPECT_EQ(m.confirmedCount(), 0);
  sight(m, {{0.99f, 2.03f}}, 66000);
  ASSERT_EQ(m.confirmedCount(), 1);
  EXPECT_NEAR(m[0].p.x, 1.01f, 1e-3f);
  EXPECT_NEAR(m[0].p.y, 2.0033f, 1e-3f);
  EXPECT_NEAR(m[0].last.x, 0.99f, 1e-6f);
}

TEST(BallMap, KeepsTwoNearbyBallsSeenInOneFrameApart) {
  BallMap m;
  for (int k = 0; k < 3; ++k) sight(m, {{1.0f, 2.0f}, {1.1f, 2.0f}}, static_cast<std::uint64_t>(k) * 33000);
  EXPECT_EQ(m.confirmedCount(), 2);
}

TEST(BallMap, ForgetsAGhostThatIsNotSeenAgain) {
  BallMap m;
  sight(m, {{3.0f, 0.0f}}, 0);
  for (int k = 1; k < 60; ++k) sight(m, {}, static_cast<std::uint64_t>(k) * 33000);
  EXPECT_EQ(m.size(), 0);
}

TEST(BallMap, DropsAConfirmedBallOnlyWhenItShouldHaveBeenSeen) {
  BallMap::Def def;
  BallMap m(def);
  for (int k = 0; k < 3; ++k) sight(m, {{1.0f, 1.0f}}, static_cast<std::uint64_t>(k) * 33000);
  for (int k = 3; k < 100; ++k) sight(m, {}, static_cast<std::uint64_t>(k) * 33000, false);  // out of view
  EXPECT_EQ(m.confirmedCount(), 1);
  for (int k = 100; k < 100 + def.miss_limit; ++k) sight(m, {}, static_cast<std::uint64_t>(k) * 33000, true);
  EXPECT_EQ(m.confirmedCount(), 1);
  sight(m, {}, 5000000, true);
  EXPECT_EQ(m.confirmedCount(), 0);
}

TEST(BallMap, CollectRemovesConfirmedBallsInTheBoxAndCountsThem) {
  BallMap m;
  for (int k = 0; k < 3; ++k) sight(m, {{0.0f, 0.2f}, {2.0f, 2.0f}}, static_cast<std::uint64_t>(k) * 33000);
  const int n = m.collect([](Point p) { return p.y < 0.3f && p.x > -0.1f && p.x < 0.1f; });
  EXPECT_EQ(n, 1);
  EXPECT_EQ(m.collected(), 1);
  ASSERT_EQ(m.size(), 1);
  EXPECT_NEAR(m[0].p.x, 2.0f, 1e-6f);
}

TEST(BallMap, StaysWithinItsCapacity) {
  BallMap m;
  m.beginFrame();
  for (int i = 0; i < 2 * kMaxBalls; ++i) m.observe({static_cast<float>(i), 0.0f}, 1.0f, 0);
  EXPECT_EQ(m.size(), kMaxBalls);
}

}  // namespace
}  // namespace fw
