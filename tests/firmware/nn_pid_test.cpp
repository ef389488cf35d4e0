#include "firmware/core/nn_pid.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace fw {
namespace {

struct Drive {
  bool reached = false;
  double min_theta = 0, max_theta = 0;
  double max_omega_step = 0, max_omega = 0;
  double min_theta_approach = 0;  // while more than 5 cm away: closer, the bearing of a point
                                  // millimetres ahead swings with every millimetre of offset
};

// Eq. 5 with the trained controller, at the paper's 0.5 m/s.
Drive drive(double distance, double bearing) {
  NnPid pid(NnPidDef{}, trainedNnPidWeights());
  double theta = bearing, L = distance, prev = 0;
  Drive r{false, bearing, bearing, 0, 0, bearing};
  for (double t = 0; t < 30.0; t += 0.005) {
    const double w = pid.update(static_cast<float>(theta));
    r.max_omega_step = std::max(r.max_omega_step, std::abs(w - prev));
    r.max_omega = std::max(r.max_omega, std::abs(w));
    prev = w;
    theta += (0.5 * std::sin(theta) / L - w) * 0.005;
    L -= 0.5 * std::cos(theta) * 0.005;
    r.min_theta = std::min(r.min_theta, theta);
    if (L > 0.05) r.min_theta_approach = std::min(r.min_theta_approach, theta);
    r.max_theta = std::max(r.max_theta, theta);
    if (L < 0.005) {
      r.reached = true;
      break;
    }
  }
  return r;
}

TEST(NnPid, TrainedControllerReachesTargetsWithinItsLimits) {
  const NnPidDef def;
  for (double d : {1.0, 2.5, 4.0})
    for (double b : {-1.0, -0.3, 0.2, 0.9}) {
      const Drive r = drive(d, b);
      EXPECT_TRUE(r.reached) << d << " m at " << b << " rad";
      EXPECT_LE(r.max_omega, def.omega_max + 1e-6);
      EXPECT_LE(r.max_omega_step, def.alpha_max * def.dt + 1e-6);
    }
}

// The paper's fig. 15: from the origin, heading +y at 0.5 m/s, to (-2.8, 4.6): θ0 = atan(2.8/4.6),
// the target to the left; ω first grows, then shrinks as θ falls, without overshoot.
TEST(NnPid, ReproducesFigure15WithoutOvershoot) {
  const Drive r = drive(std::hypot(2.8, 4.6), std::atan2(2.8, 4.6));
  EXPECT_TRUE(r.reached);
  EXPECT_GT(r.min_theta_approach, -0.01);  // θ never swings past the target's line by more than 0.6°
}

TEST(NnPid, GainsStayInTheirRanges) {
  const NnPidDef def;
  NnPid pid(def, trainedNnPidWeights());
  for (double e = -2.0; e <= 2.0; e += 0.05) {
    pid.update(static_cast<float>(e));
    EXPECT_GE(pid.kp(), 0.0f);
    EXPECT_LE(pid.kp(), def.kp_max);
    EXPECT_GE(pid.ki(), 0.0f);
    EXPECT_LE(pid.ki(), def.ki_max);
    EXPECT_GE(pid.kd(), 0.0f);
    EXPECT_LE(pid.kd(), def.kd_max);
  }
}

}  // namespace
}  // namespace fw
