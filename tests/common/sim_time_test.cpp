#include "common/sim_time.hpp"

#include <gtest/gtest.h>

namespace hil {
namespace {

using namespace time_literals;

TEST(SimTime, CountsWholeMicroseconds) {
  EXPECT_EQ(SimTime::ms(5).count(), 5000);
  EXPECT_EQ(SimTime::s(2).count(), 2'000'000);
  EXPECT_EQ((3_ms + 250_us).count(), 3250);
  EXPECT_EQ(1_s / 5_ms, 200);
  EXPECT_EQ((1_s % 300_ms).count(), 100'000);
  EXPECT_EQ((4 * 5_ms).count(), 20'000);
}

TEST(SimTime, ConvertsSecondsRoundingToTheNearestMicrosecond) {
  EXPECT_EQ(SimTime::seconds(0.0000014).count(), 1);
  EXPECT_EQ(SimTime::seconds(0.0000016).count(), 2);
  EXPECT_EQ(SimTime::seconds(-0.0000016).count(), -2);
  EXPECT_EQ(SimTime::seconds(1.0 / 30.0).count(), 33'333);
  EXPECT_DOUBLE_EQ(SimTime::ms(1500).toSeconds(), 1.5);
}

TEST(SimTime, AccumulatesWithoutDrift) {
  SimTime t;
  for (int i = 0; i < 1'000'000; ++i) t += 1_ms;
  EXPECT_EQ(t, 1000_s);
}

TEST(SimTime, OrdersAndPrintsExactly) {
  EXPECT_LT(999_us, 1_ms);
  EXPECT_EQ(SimTime::us(12'345'678).str(), "12.345678s");
  EXPECT_EQ(SimTime::us(-5).str(), "-0.000005s");
  EXPECT_EQ(SimTime::zero().str(), "0.000000s");
}

}  // namespace
}  // namespace hil
