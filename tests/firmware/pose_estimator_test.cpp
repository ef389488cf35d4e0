#include "firmware/core/pose_estimator.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "firmware/core/angles.hpp"

namespace fw {
namespace {

// A robot turning in place at 0.5 rad/s: encoders counting it, the gyro measuring it until it
// stops reporting at 2 s, the magnetometer silent (so only the rates move the heading).
float headingAfter(bool gyro_outage) {
  const RobotConfig c;
  PoseEstimator e(c.nav, c.drive);
  e.onFix(c.nav.origin_lat_e7, c.nav.origin_lon_e7);
  e.onMagnetic(0.0f);
  e.start();
  const float rate = 0.5f, counts_per_m = static_cast<float>(c.drive.counts_per_rev) / (2.0f * kPi * c.drive.wheel_radius);
  const float start = e.yaw();
  for (int k = 1; k <= 800; ++k) {  // 4 s of 5 ms cycles
    const std::uint64_t t = static_cast<std::uint64_t>(k) * 5000;
    const float turned = rate * static_cast<float>(t) * 1e-6f, wheel = turned * 0.5f * c.drive.track_width * counts_per_m;
    e.onEncoders(static_cast<std::int32_t>(std::lround(-wheel)), static_cast<std::int32_t>(std::lround(wheel)), t);
    if (!gyro_outage || t < 2000000) e.onGyro(rate, t);
    e.cycle(t);
  }
  return wrapPi(e.yaw() - start);
}

TEST(PoseEstimator, FollowsTheGyroAndThroughAGyroOutageTheEncoders) {
  EXPECT_NEAR(headingAfter(false), wrapPi(0.5f * 4.0f), 0.02f);
  EXPECT_NEAR(headingAfter(true), wrapPi(0.5f * 4.0f), 0.03f);  // not frozen at 1.0 rad, not running on a stale rate
}

TEST(PoseEstimator, EncoderSamplesReadLateOrInABurstGiveNoSpeedSpike) {
  // 1 m/s, a sample every 5 ms: the 3rd read 2.4 ms late, then the bus stalls for 40 ms and the
  // 6th, 7th and 8th are read 2 us apart. Before, a burst read as Δcounts / 2 us (2500 m/s);
  // now samples are whole cycles apart: exact within half a cycle of jitter, and after a stall
  // one speed too low, never a spike (ENCODERS has no sample counter to do better).
  const RobotConfig c;
  PoseEstimator e(c.nav, c.drive);
  const double counts_per_m = c.drive.counts_per_rev / (2.0 * kPi * c.drive.wheel_radius);
  const std::uint64_t arrivals[] = {0, 5000, 12400, 15000, 20000, 60000, 60002, 60004};
  for (int i = 0; i < 8; ++i) {  // arrival i carries the sample taken at i × 5 ms
    const auto n = static_cast<std::int32_t>(std::lround(i * 0.005 * counts_per_m));
    e.onEncoders(n, n, arrivals[i]);
    if (i == 0) continue;
    if (i == 5) {
      EXPECT_LT(e.speed(), 1.0f);  // the stalled one: 8 cycles apart by its arrival
    } else {
      EXPECT_NEAR(e.speed(), 1.0f, 0.02f) << "arrival " << i;
    }
  }
  EXPECT_EQ(PoseEstimator::samplingInterval(2), 5000u);
  EXPECT_EQ(PoseEstimator::samplingInterval(7400), 5000u);
  EXPECT_EQ(PoseEstimator::samplingInterval(9990), 10000u);
}

}  // namespace
}  // namespace fw
