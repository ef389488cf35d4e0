#include "plant/sensors/imu.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "plant_test_support.hpp"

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
  EXPECT_LT(std::abs(st.gyro_mean.z()), 4 * def.gyro_bias_sigma);
  ImuDef unbiased = def;
  unbiased.accel_bias_sigma = unbiased.gyro_bias_sigma = 0.0;
  EXPECT_EQ(collect(unbiased, plant::Truth{}, 10).accel_mean.x(), 0.0);
  EXPECT_NE(st.accel_mean.x(), 0.0);  // the bias is what moved it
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

TEST(Imu, ReportsTheMagneticHeadingOfTheChassis) {
  ImuDef def;
  def.heading_noise = 0.0;
  Imu imu(def);
  plant::Truth t;
  t.chassis.pose.heading = 0.3;
  Rng rng(2);
  const ImuSample s = imu.sample(t, SimTime::zero(), rng);
  EXPECT_NEAR(s.heading, magneticHeading(0.3 - def.heading_bias, def.declination), 1e-12);
  def.heading_noise = degToRad(1.0);
  Imu noisy(def);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < 5000; ++i) {
    const double e = noisy.sample(t, SimTime::ms(5) * i, rng).heading - s.heading;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / 5000, 0.0, 4 * def.heading_noise / std::sqrt(5000.0));
  EXPECT_NEAR(std::sqrt(sum2 / 5000), def.heading_noise, 0.05 * def.heading_noise);
}

TEST(Imu, OnAnArcFeelsTheCentripetalAcceleration) {
  plant::Plant plant(plant::testing::emptyArena(), 1);
  const double v = 0.4, w = 0.8;
  plant::testing::drive(plant, plant::testing::wheelsFor(plant.def().chassis, v, w), 2_s);
  ImuDef def;
  def.accel_bias_sigma = def.gyro_bias_sigma = 0.0;
  Imu imu(def);
  Rng rng(3);
  Eigen::Vector3d accel = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero();
  const int n = 400;
  plant::testing::drive(plant, plant::testing::wheelsFor(plant.def().chassis, v, w), 2_s, [&](const plant::Plant& p) {
    if (p.now().count() % 5000 != 0) return;
    const ImuSample s = imu.sample(p.truth(), p.now(), rng);
    accel += s.accel / n;
    gyro += s.gyro / n;
  });
  EXPECT_NEAR(accel.y(), v * w, 0.01);  // towards the centre of the turn: left
  EXPECT_NEAR(accel.x(), 0.0, 0.01);
  EXPECT_NEAR(gyro.z(), w, 0.001);
}

TEST(Imu, MagneticHeadingIsClockwiseFromMagneticNorth) {
  EXPECT_NEAR(magneticHeading(0.5 * kPi, 0.0), 0.0, 1e-12);     // facing north
  EXPECT_NEAR(magneticHeading(0.0, 0.0), 0.5 * kPi, 1e-12);     // east
  EXPECT_NEAR(magneticHeading(kPi, 0.0), 1.5 * kPi, 1e-12);     // west
  // Magnetic north 9.6° west of true north: true north reads 9.6°.
  EXPECT_NEAR(magneticHeading(0.5 * kPi, degToRad(-9.6)), degToRad(9.6), 1e-12);
  EXPECT_NEAR(magneticHeading(0.5 * kPi, degToRad(9.6)), 2 * kPi - degToRad(9.6), 1e-12);
  EXPECT_LT(magneticHeading(0.5 * kPi - 1e-17, 0.0), 2 * kPi);
}

}  // namespace
}  // namespace hil::sensors
