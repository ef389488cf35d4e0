// The firmware's stereo locator (firmware/core/stereo_locator.cpp) against the bench's camera
// model: balls projected by the bench (OpenCV, with lens distortion) are located back.
#include "firmware/core/stereo_locator.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "plant/plant_def.hpp"
#include "plant/sensors/camera.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

struct Bench {
  hil::plant::PlantDef plant;
  hil::sensors::StereoCamera camera{hil::sensors::SensorSuiteDef{}.camera, plant.chassis, plant.ball.radius};
  fw::StereoLocator locator{fw::RobotConfig{}.camera, 0.02f};

  bool inImage(const Vector2d& px) const {
    const auto& k = camera.def().intrinsics;
    return px.x() >= 0.0 && px.x() < k.width && px.y() >= 0.0 && px.y() < k.height;
  }
  // Pixels of a body-frame point in both images; false unless in front of both and inside both.
  bool pixels(const Vector3d& body, Vector2d& left, Vector2d& right) const {
    const Vector3d cl = camera.toCamera(body, true), cr = camera.toCamera(body, false);
    if (cl.z() <= 0.05 || cr.z() <= 0.05) return false;
    left = camera.project(cl);
    right = camera.project(cr);
    return inImage(left) && inImage(right);
  }
  fw::Located locate(const Vector2d& l, const Vector2d& r) const {
    return locator.locate(static_cast<float>(l.x()), static_cast<float>(l.y()), static_cast<float>(r.x()),
                          static_cast<float>(r.y()));
  }
  Vector3d floorBall(double x, double y) const { return {x, y, plant.ball.radius}; }
};

TEST(StereoLocator, LocatesNoiseFreeFloorBallsWithinOneCentimetre) {
  const Bench b;
  double worst = 0.0;
  Vector2d worst_at{0.0, 0.0};
  int located = 0;
  for (double x = 0.5; x <= 4.0 + 1e-9; x += 0.125) {
    for (double y = -1.5; y <= 1.5 + 1e-9; y += 0.125) {
      Vector2d l, r;
      if (!b.pixels(b.floorBall(x, y), l, r)) continue;
      const fw::Located got = b.locate(l, r);
      EXPECT_TRUE(got.ok) << "ball at (" << x << ", " << y << ") not located";
      if (!got.ok) continue;
      ++located;
      const double err = std::hypot(got.body.x - x, got.body.y - y);
      EXPECT_NEAR(got.range, std::hypot(x, y), 0.01);
      if (err > worst) {
        worst = err;
        worst_at = {x, y};
      }
    }
  }
  std::ostringstream msg;
  msg << "worst error " << worst * 1000.0 << " mm at (" << worst_at.x() << ", " << worst_at.y() << ") over " << located
      << " balls";
  SCOPED_TRACE(msg.str());
  std::cout << "[ stereo   ] " << msg.str() << "\n";
  EXPECT_GE(located, 200);  // the grid really covers the view
  EXPECT_LT(worst, 0.01);
}

TEST(StereoLocator, UndistortInvertsOpenCvsDistortionOverTheWholeImage) {
  const Bench b;
  double worst = 0.0;
  int checked = 0;
  for (double xn = -0.80; xn <= 0.80 + 1e-9; xn += 0.04) {
    for (double yn = -0.60; yn <= 0.60 + 1e-9; yn += 0.04) {
      const Vector2d px = b.camera.project({xn, yn, 1.0});
      if (!b.inImage(px)) continue;
      ++checked;
      float x = 0.0f, y = 0.0f;
      b.locator.undistort(static_cast<float>(px.x()), static_cast<float>(px.y()), x, y);
      worst = std::max({worst, std::fabs(x - xn), std::fabs(y - yn)});
      EXPECT_NEAR(x, xn, 1e-4) << "pixel (" << px.x() << ", " << px.y() << ")";
      EXPECT_NEAR(y, yn, 1e-4) << "pixel (" << px.x() << ", " << px.y() << ")";
    }
  }
  std::cout << "[ undistort] worst error " << worst << " (normalised) over " << checked << " points\n";
  EXPECT_GE(checked, 500);
  // Distortion is not the identity here: the corner pixel is far from its pinhole position.
  const auto& k = b.camera.def().intrinsics;
  const Vector2d corner = b.camera.project({0.7, 0.5, 1.0});
  EXPECT_GT(std::hypot(corner.x() - (k.cx + 0.7 * k.fx), corner.y() - (k.cy + 0.5 * k.fy)), 10.0);
}

TEST(StereoLocator, RejectsDetectionsWhoseDisparityDisagreesWithTheGroundDepth) {
  const Bench b;
  for (const Vector2d& at : {Vector2d{2.0, 0.3}, Vector2d{1.0, -0.4}, Vector2d{3.0, 0.0}}) {
    Vector2d l, r;
    ASSERT_TRUE(b.pixels(b.floorBall(at.x(), at.y()), l, r));
    ASSERT_TRUE(b.locate(l, r).ok) << "the true detection at (" << at.x() << ", " << at.y() << ") must pass";
    // Known firmware bug (reported, left failing): the gate sizes the stereo sigma from the
    // detection's own stereo depth, so a too-small disparity widens its own allowance.
    const Vector2d ghosts[] = {{r.x() + 8.0, r.y()}, {r.x() - 8.0, r.y()}, {l.x() - 1.0, r.y()}};  // last: 1 px
    for (const Vector2d& ghost : ghosts) {
      const fw::Located got = b.locate(l, ghost);
      EXPECT_FALSE(got.ok) << "ghost of (" << at.x() << ", " << at.y() << "): left (" << l.x() << ", " << l.y()
                           << "), right (" << ghost.x() << ", " << ghost.y() << "), disparity " << l.x() - ghost.x()
                           << " px instead of " << l.x() - r.x() << "; located at (" << got.body.x << ", "
                           << got.body.y << ")";
    }
    EXPECT_FALSE(b.locate(l, l).ok) << "zero disparity";
  }
  // Something real but not on the floor (15 cm up, below the camera): its true disparity
  // contradicts the floor depth of its ray.
  Vector2d l, r;
  ASSERT_TRUE(b.pixels({2.0, 0.0, 0.15}, l, r));
  EXPECT_FALSE(b.locate(l, r).ok);
}

TEST(StereoLocator, ExpectsToSeeABallAheadButNotBehindOrUnderTheRobot) {
  const Bench b;
  EXPECT_TRUE(b.locator.expectsToSee({2.0f, 0.0f}));
  EXPECT_FALSE(b.locator.expectsToSee({-1.0f, 0.0f}));
  EXPECT_FALSE(b.locator.expectsToSee({0.1f, 0.0f}));
  EXPECT_FALSE(b.locator.expectsToSee({2.0f, 3.0f}));  // far off to the side
}

// Whatever the firmware expects to see, the bench's camera does put in both images.
TEST(StereoLocator, ExpectsToSeeOnlyBallsInsideBothBenchImages) {
  const Bench b;
  int expected = 0;
  for (double x = -1.0; x <= 5.0 + 1e-9; x += 0.1) {
    for (double y = -3.0; y <= 3.0 + 1e-9; y += 0.1) {
      if (!b.locator.expectsToSee({static_cast<float>(x), static_cast<float>(y)})) continue;
      ++expected;
      Vector2d l, r;
      EXPECT_TRUE(b.pixels(b.floorBall(x, y), l, r)) << "expected but outside an image: (" << x << ", " << y << ")";
    }
  }
  EXPECT_GE(expected, 200);
}

}  // namespace
