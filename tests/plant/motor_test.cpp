#include "plant/motor.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/units.hpp"

namespace hil::plant {
namespace {

using namespace time_literals;

TEST(WheelMotor, FollowsSmallStepsWithItsTimeConstant) {
  WheelMotorDef def;
  def.max_accel_rpm_per_s = 1e6;  // ramp out of the way: pure first-order lag
  WheelMotor m(def);
  const double target = rpmToRadPerSec(10.0);
  for (int i = 0; i < 50; ++i) m.step(target, 1_ms);  // one time constant (50 ms)
  EXPECT_NEAR(m.speed() / target, 1.0 - std::exp(-1.0), 1e-9);
}

TEST(WheelMotor, RampLimitsLargeSteps) {
  WheelMotorDef def;
  WheelMotor m(def);
  for (int i = 0; i < 100; ++i) m.step(rpmToRadPerSec(180.0), 1_ms);
  EXPECT_NEAR(m.speed(), rpmToRadPerSec(def.max_accel_rpm_per_s) * 0.1, 1e-9);
}

TEST(WheelMotor, DriverClampsTargetsToMaxSpeed) {
  WheelMotorDef def;
  WheelMotor m(def);
  for (int i = 0; i < 3000; ++i) m.step(rpmToRadPerSec(1e4), 1_ms);
  EXPECT_DOUBLE_EQ(m.target(), rpmToRadPerSec(def.max_speed_rpm));
  EXPECT_NEAR(m.speed(), rpmToRadPerSec(def.max_speed_rpm), 1e-9);
  for (int i = 0; i < 3000; ++i) m.step(-rpmToRadPerSec(1e4), 1_ms);
  EXPECT_NEAR(m.speed(), -rpmToRadPerSec(def.max_speed_rpm), 1e-9);
}

TEST(WheelMotor, TreatsNonFiniteTargetsAsStop) {
  WheelMotor m{WheelMotorDef{}};
  for (int i = 0; i < 500; ++i) m.step(10.0, 1_ms);
  for (int i = 0; i < 2000; ++i) m.step(std::numeric_limits<double>::quiet_NaN(), 1_ms);
  EXPECT_EQ(m.target(), 0.0);
  EXPECT_NEAR(m.speed(), 0.0, 1e-9);
}

TEST(WheelMotor, IntegratesTheWheelAngle) {
  WheelMotorDef def;
  def.max_accel_rpm_per_s = 1e6;
  def.time_constant = 1e-4;
  WheelMotor m(def);
  for (int i = 0; i < 2000; ++i) m.step(kPi, 1_ms);  // half a turn per second for 2 s
  // Less the half step the wheel needs to reach its speed (trapezoidal integration).
  EXPECT_NEAR(m.angle(), 2.0 * kPi - 0.5 * kPi * 1e-3, 1e-6);
}

}  // namespace
}  // namespace hil::plant
