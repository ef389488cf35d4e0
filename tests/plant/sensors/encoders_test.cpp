#include "plant/sensors/encoders.hpp"

#include <gtest/gtest.h>

#include "common/units.hpp"
#include "plant_test_support.hpp"

namespace hil::sensors {
namespace {

using namespace time_literals;

TEST(Encoders, CountAKnownWheelRotation) {
  Encoders enc(EncoderDef{});
  plant::Truth t;
  t.wheels[plant::kLeft].angle = 2 * kPi * 3.25;
  t.wheels[plant::kRight].angle = -2 * kPi * 0.5;
  Rng rng(1);
  const EncoderSample s = enc.sample(t, 5_ms, rng);
  EXPECT_EQ(s.left, 1320 * 13 / 4);
  EXPECT_EQ(s.right, -660);
  EXPECT_EQ(s.stamp.valid, 5_ms);
}

TEST(Encoders, QuantiseDownToWholeCounts) {
  Encoders enc(EncoderDef{});
  plant::Truth t;
  const double count = 2 * kPi / 1320;
  t.wheels[plant::kLeft].angle = 10.9 * count;
  t.wheels[plant::kRight].angle = -0.1 * count;
  Rng rng(1);
  const EncoderSample s = enc.sample(t, SimTime::zero(), rng);
  EXPECT_EQ(s.left, 10);
  EXPECT_EQ(s.right, -1);
}

TEST(Encoders, WrapLikeA32BitCounter) {
  Encoders enc(EncoderDef{});
  plant::Truth t;
  const double count = 2 * kPi / 1320;
  t.wheels[plant::kLeft].angle = (2147483647.0 + 10.5) * count;  // INT32_MAX + 10 counts
  Rng rng(1);
  EXPECT_EQ(enc.sample(t, SimTime::zero(), rng).left, -2147483648 + 9);  // INT32_MAX + 1 wraps to INT32_MIN
}

TEST(Encoders, SlippingWheelsCountMoreThanTheGroundMoved) {
  plant::PlantDef def = plant::testing::emptyArena();
  def.chassis.traction_mu = 0.05;
  plant::Plant plant(def, 1);
  plant::testing::drive(plant, {200.0, 200.0}, 500_ms);
  Encoders enc(EncoderDef{});
  Rng rng(1);
  const EncoderSample s = enc.sample(plant.truth(), plant.now(), rng);
  const double counted = s.left * 2 * kPi / 1320 * def.chassis.wheel_radius;  // m
  const double moved = plant.truth().chassis.pose.position.norm();
  EXPECT_GT(counted, 1.5 * moved);
}

}  // namespace
}  // namespace hil::sensors
