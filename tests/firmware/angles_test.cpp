#include "firmware/core/angles.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace fw {
namespace {

TEST(Angles, PaperBearingAgreesWithAtan2InEveryQuadrantAndOnTheAxes) {
  // Robot frame: x right, y forward; clockwise-positive bearing = atan2(x, y).
  const float pts[][2] = {{1, 2}, {-1, 2}, {1, -2}, {-1, -2}, {3, -0.5f}, {-3, -0.5f},
                          {0, 1}, {0, -1}, {1, 0}, {-1, 0}, {0.001f, -5}, {-0.001f, -5}};
  for (const auto& p : pts) {
    SCOPED_TRACE(testing::Message() << "x=" << p[0] << " y=" << p[1]);
    const float expected = p[0] == 0.0f && p[1] < 0.0f ? kPi : std::atan2(p[0], p[1]);
    EXPECT_NEAR(paperBearing(p[0], p[1]), expected, 1e-5f);
  }
  EXPECT_EQ(paperBearing(0, 0), 0.0f);
}

TEST(Angles, RobotFrameOfEquation6PutsTheHeadingOnTheForwardAxis) {
  const Point robot{2.0f, 1.0f};
  // Heading north (yaw π/2): a point 1 m north is straight ahead, one 1 m east is to the right.
  Point r = toRobotFrame({2.0f, 2.0f}, robot, 0.5f * kPi);
  EXPECT_NEAR(r.x, 0.0f, 1e-6f);
  EXPECT_NEAR(r.y, 1.0f, 1e-6f);
  r = toRobotFrame({3.0f, 1.0f}, robot, 0.5f * kPi);
  EXPECT_NEAR(r.x, 1.0f, 1e-6f);
  EXPECT_NEAR(r.y, 0.0f, 1e-6f);
  // Heading west: the same eastern point is behind.
  r = toRobotFrame({3.0f, 1.0f}, robot, kPi);
  EXPECT_NEAR(std::fabs(paperBearing(r.x, r.y)), kPi, 1e-5f);
}

TEST(Angles, CameraBearingOfEquation3SpansTheHalfFieldOfView) {
  const float theta_max = 0.6109f, x_max = 320.0f;  // 35°, half a 640 px image
  EXPECT_NEAR(cameraBearing(x_max, theta_max, x_max), theta_max, 1e-6f);
  EXPECT_NEAR(cameraBearing(-x_max, theta_max, x_max), -theta_max, 1e-6f);
  EXPECT_EQ(cameraBearing(0.0f, theta_max, x_max), 0.0f);
  EXPECT_NEAR(cameraBearing(160.0f, theta_max, x_max), std::atan(0.5f * std::tan(theta_max)), 1e-6f);
}

TEST(Angles, WrapPiFoldsIntoTheHalfOpenInterval) {
  EXPECT_NEAR(wrapPi(3.0f * kPi), -kPi, 1e-5f);
  EXPECT_NEAR(wrapPi(-0.5f * kPi), -0.5f * kPi, 1e-6f);
  EXPECT_NEAR(wrapPi(7.0f), 7.0f - 2.0f * kPi, 1e-5f);
  for (float a = -20.0f; a < 20.0f; a += 0.37f) {
    const float w = wrapPi(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-4f);
  }
}

}  // namespace
}  // namespace fw
