#include "plant/sensors/imu.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace hil::sensors {
namespace {

using namespace time_literals;

struct Stats {
  Eigen::Vector3d accel_mean = Eigen::Vector3d::Zero(), gyro_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sd = Eigen::Vector3d::Zero();
};

Stats collect(const ImuDef& def, const plant::Truth& truth, int n) {
  Imu imu(def);
  Rng rng(6);
  Eigen::Vector3d s = Eigen::Vector3d::Zero(), s2 = Eigen::Vector3d::Zero(), g = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const ImuSample x = imu.sample(truth, SimTime::ms(5) * i, rng);
    s += x.accel;
    s2 += x.accel.cwiseProduct(x.accel);
    g += x.gyro;
  }
  Stats st;
  st.accel_mean = s / n;
  st.gyro_mean = g / n;
  st.accel_sd = (s2 / n - st.accel_mean.cwiseProduct(st.accel_mean)).cwiseSqrt();
  return st;
}

TEST(Imu, AtRestReadsGravityOnZAndNoHorizontalAccelerationOrYawRate) {
  ImuDef def;
  def.accel_bias_sigma = def.gyro_bias_sigma = 0.0;
  const int n = 20000;
  const Stats st = collect(def, plant::Truth{}, n);
  const double tol_a = 4 * def.accel_noise / std::sqrt(n), tol_g = 4 * def.gyro_noise / std::sqrt(n);
  EXPECT_NEAR(st.accel_mean.x(), 0.0, tol_a);
  EXPECT_NEAR(st.accel_mean.y(), 0.0, tol_a);
  EXPECT_NEAR(st.accel_mean.z(), kStandardGravity, tol_a);
  EXPECT_NEAR(st.gyro_mean.z(), 0.0, tol_g);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(st.accel_sd[i], def.accel_noise, 0.03 * def.accel_noise);
}

TEST(Imu, BiasStaysWithinItsSigmaAtRest) {
  ImuDef def;
  def.accel_noise = def.gyro_noise = 0.0;
  const Stats st = collect(def, plant::Truth{}, 2000);
  EXPECT_LT(std::abs(st.accel_mean.x()), 4 * def.accel_bias_sigma);
  EXPECT_GT(std::abs(st.accel_mean.x()), 0.0);  // a real part is never exactly zero
  EXPECT_LT(std::abs(st.gyro_mean.z()), 4 * def.gyro_bias_sigma);
}

TEST(Imu, MeasuresBodyAccelerationAndYawRate) {
  ImuDef def;
  def.accel_bias_sigma = def.gyro_bias_sigma = 0.0;
  plant::Truth t;
  t.chassis.accel_body = {1.2, -0.4};
  t.chassis.yaw_rate = 0.7;
  const Stats st = collect(def, t, 5000);
  EXPECT_NEAR(st.accel_mean.x(), 1.2, 0.005);
  EXPECT_NEAR(st.accel_mean.y(), -0.4, 0.005);
  EXPECT_NEAR(st.gyro_mean.z(), 0.7, 0.001);
}

TEST(Imu, SaturatesAtFullScale) {
  ImuDef def;
  plant::Truth t;
  t.chassis.accel_body = {45.0, -45.0};
  t.chassis.yaw_rate = 10.0;
  Imu imu(def);
  Rng rng(1);
  const ImuSample s = imu.sample(t, SimTime::zero(), rng);
  EXPECT_EQ(s.accel.x(), def.accel_range);
  EXPECT_EQ(s.accel.y(), -def.accel_range);
  EXPECT_EQ(s.gyro.z(), def.gyro_range);
}

TEST(Imu, MagneticHeadingIsClockwiseFromMagneticNorth) {
  EXPECT_NEAR(magneticHeading(0.5 * kPi, 0.0), 0.0, 1e-12);     // facing north
  EXPECT_NEAR(magneticHeading(0.0, 0.0), 0.5 * kPi, 1e-12);     // east
  EXPECT_NEAR(magneticHeading(kPi, 0.0), 1.5 * kPi, 1e-12);     // west
  // Magnetic north 9.6° west of true north: true north reads 9.6°.
  EXPECT_NEAR(magneticHeading(0.5 * kPi, degToRad(-9.6)), degToRad(9.6), 1e-12);
  EXPECT_NEAR(magneticHeading(0.5 * kPi, degToRad(9.6)), 2 * kPi - degToRad(9.6), 1e-12);
}

}  // namespace
}  // namespace hil::sensors
