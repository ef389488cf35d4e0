#include "firmware/core/heading_filter.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "firmware/core/angles.hpp"
#include "firmware/core/rng.hpp"

namespace fw {
namespace {

float gauss(Rng& rng) {  // Box–Muller, one value
  const float u = rng.uniform() + 1e-7f, v = rng.uniform();
  return std::sqrt(-2.0f * std::log(u)) * std::cos(2.0f * kPi * v);
}

TEST(HeadingFilter, EstimatesTheGyroBiasAndFollowsATurn) {
  HeadingFilter f;
  f.reset(0.0f, 0.0f);
  Rng rng(3);
  const float bias = 0.004f, dt = 0.005f;  // rad/s
  float yaw = 0.0f;
  for (int k = 0; k < 40000; ++k) {  // 200 s
    const float rate = k < 20000 ? 0.0f : 0.5f * std::sin(0.02f * static_cast<float>(k) * dt);
    yaw = wrapPi(yaw + rate * dt);
    f.predict(rate + bias + 0.0015f * gauss(rng), dt);
    if (k % 1 == 0) f.updateYaw(wrapPi(yaw + 0.02f * gauss(rng)));
  }
  EXPECT_NEAR(f.bias(), bias, 0.001f);
  EXPECT_NEAR(wrapPi(f.yaw() - yaw), 0.0f, 0.01f);
  EXPECT_LT(f.yawSigma(), 0.02f);
}

TEST(HeadingFilter, CorrectsAcrossTheWrapWithoutJumpingTheLongWayRound) {
  HeadingFilter f;
  f.reset(kPi - 0.01f, 0.0f);
  f.updateYaw(-kPi + 0.01f);  // 0.02 rad away across ±π
  EXPECT_GT(std::cos(f.yaw() - kPi), 0.9998f);
}

TEST(HeadingFilter, MagneticHeadingBecomesEnuYawWithDeclination) {
  EXPECT_NEAR(yawFromMagnetic(0.0f, 0.0f), 0.5f * kPi, 1e-6f);   // north
  EXPECT_NEAR(yawFromMagnetic(0.5f * kPi, 0.0f), 0.0f, 1e-6f);   // east
  // Declination 10° W: magnetic north points 10° west of true north, i.e. yaw π/2 + 10°.
  const float decl = -10.0f * kPi / 180.0f;
  EXPECT_NEAR(yawFromMagnetic(0.0f, decl), 0.5f * kPi - decl, 1e-6f);
}

}  // namespace
}  // namespace fw
