#include "plant/sensors/camera.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "plant/plant.hpp"

namespace hil::sensors {
namespace {

using namespace time_literals;

constexpr double kR = 0.02;

// A camera that sees exactly: no noise, misses, ghosts or distortion, unless a test adds them.
StereoCameraDef exactCamera() {
  StereoCameraDef d;
  d.pixel_noise = 0.0;
  d.miss_near = d.miss_far = 0.0;
  d.ghost_rate = 0.0;
  d.intrinsics.distortion = {0, 0, 0, 0, 0};
  return d;
}

// Ground truth of a robot at the origin facing +x with balls at the given body-frame points.
plant::Truth truthWith(const std::vector<Eigen::Vector2d>& balls) {
  plant::Truth t;
  t.chassis.pose = {{0.0, 0.0}, 0.0};
  for (std::size_t i = 0; i < balls.size(); ++i)
    t.floor.push_back({static_cast<plant::BallId>(i), balls[i], {0.0, 0.0}});
  return t;
}

CameraFrame look(const StereoCameraDef& def, const std::vector<Eigen::Vector2d>& balls, std::uint64_t seed = 1) {
  StereoCamera cam(def, plant::ChassisDef{}, kR);
  Rng rng(seed);
  return cam.sample(truthWith(balls), SimTime::zero(), rng);
}

TEST(StereoCamera, ProjectsAPointWhereThePinholeModelSays) {
  StereoCameraDef def = exactCamera();
  StereoCamera cam(def, plant::ChassisDef{}, kR);
  const Eigen::Vector2d px = cam.project({0.3, -0.1, 2.0});
  EXPECT_NEAR(px.x(), 457.0 * 0.15 + 320.0, 1e-9);
  EXPECT_NEAR(px.y(), 457.0 * -0.05 + 240.0, 1e-9);

  def.intrinsics.distortion = {-0.1, 0.01, 0.0, 0.0, 0.0};
  StereoCamera barrel(def, plant::ChassisDef{}, kR);
  const double x = 0.15, y = -0.05, r2 = x * x + y * y, k = 1 - 0.1 * r2 + 0.01 * r2 * r2;
  const Eigen::Vector2d d = barrel.project({0.3, -0.1, 2.0});
  EXPECT_NEAR(d.x(), 457.0 * x * k + 320.0, 1e-9);
  EXPECT_NEAR(d.y(), 457.0 * y * k + 240.0, 1e-9);
}

TEST(StereoCamera, MountGeometryPutsTheOpticalAxisWhereItPoints) {
  const StereoCameraDef def = exactCamera();
  StereoCamera cam(def, plant::ChassisDef{}, kR);
  const double d = 2.0, p = def.pitch;
  const Eigen::Vector3d on_axis{def.mount.x() + d * std::cos(p), 0.0, def.height - d * std::sin(p)};
  const Eigen::Vector3d l = cam.toCamera(on_axis, true), r = cam.toCamera(on_axis, false);
  EXPECT_NEAR(l.x(), 0.5 * def.baseline, 1e-12);
  EXPECT_NEAR(r.x(), -0.5 * def.baseline, 1e-12);
  EXPECT_NEAR(l.y(), 0.0, 1e-12);
  EXPECT_NEAR(l.z(), d, 1e-12);
  // Left in the body frame (+y) is left in the image (smaller u).
  EXPECT_LT(cam.toCamera(on_axis + Eigen::Vector3d{0, 0.5, 0}, true).x(), l.x());
}

TEST(StereoCamera, BearingFollowsThePapersFormulaForACentredCamera) {
  StereoCameraDef def = exactCamera();
  def.pitch = 0.0;
  def.height = kR;         // ball centres on the optical axis's plane
  def.mount = {0.25, 0.0};  // ahead of the body, so nothing hides the floor
  const std::vector<Eigen::Vector2d> balls{{1.5, 0.0}, {2.0, 0.6}, {2.5, -0.9}, {1.2, 0.5}, {3.0, -1.5}};
  const CameraFrame f = look(def, balls);
  ASSERT_EQ(f.detections.size(), balls.size());
  const double theta_max = def.intrinsics.halfFovX(), x_max = def.intrinsics.cx;
  for (const CameraDetection& det : f.detections) {
    const Eigen::Vector2d b = balls[det.truth_id];
    // True bearing from the left optical centre, positive to the right as the image x runs.
    const double truth = std::atan2(-(b.y() - 0.5 * def.baseline), b.x() - def.mount.x());
    EXPECT_NEAR(paperBearing(det.u_left - def.intrinsics.cx, theta_max, x_max), truth, 1e-9);
  }
}

TEST(StereoCamera, DisparityGivesTheDepth) {
  StereoCameraDef def = exactCamera();
  def.pitch = 0.0;
  const CameraFrame f = look(def, {{1.0, 0.1}, {2.5, -0.4}, {4.0, 0.3}});
  ASSERT_EQ(f.detections.size(), 3u);
  for (const CameraDetection& d : f.detections) {
    const double depth = def.intrinsics.fx * def.baseline / (d.u_left - d.u_right);
    const double truth = (d.truth_id == 0 ? 1.0 : d.truth_id == 1 ? 2.5 : 4.0) - def.mount.x();
    EXPECT_NEAR(depth, truth, 1e-9);
    EXPECT_NEAR(d.v_left, d.v_right, 1e-9);
  }
}

TEST(StereoCamera, BallDirectlyBehindAnotherIsNotDetected) {
  // A camera at ball height: the ball 0.5 m behind is on the same line of sight.
  StereoCameraDef low = exactCamera();
  low.pitch = 0.0;
  low.height = kR;
  low.mount = {0.25, 0.0};
  const CameraFrame hidden = look(low, {{1.5, 0.0}, {1.0, 0.0}});
  ASSERT_EQ(hidden.detections.size(), 1u);
  EXPECT_EQ(hidden.detections[0].truth_id, 1u);
  EXPECT_EQ(look(low, {{1.5, 0.2}, {1.0, 0.0}}).detections.size(), 2u);

  // From the mounted camera, looking down, only a ball right behind another is hidden.
  const StereoCameraDef mounted = exactCamera();
  EXPECT_EQ(look(mounted, {{1.05, 0.0}, {1.0, 0.0}}).detections.size(), 1u);
  EXPECT_EQ(look(mounted, {{1.5, 0.0}, {1.0, 0.0}}).detections.size(), 2u);
}

TEST(StereoCamera, RobotBodyHidesBallsJustAheadOfALowRearCamera) {
  StereoCameraDef def = exactCamera();
  def.mount = {-0.1, 0.0};  // behind the footprint centre, looking over the body
  const CameraFrame f = look(def, {{0.3, 0.0}, {2.0, 0.0}});
  ASSERT_EQ(f.detections.size(), 1u);
  EXPECT_EQ(f.detections[0].truth_id, 1u);
}

TEST(StereoCamera, FieldOfViewEdgeNeedsTheBallInBothImages) {
  StereoCameraDef def = exactCamera();
  def.pitch = 0.0;
  def.height = kR;
  def.mount = {0.25, 0.0};
  // The right camera loses a ball on the left first: its u reaches 0 at y = -b/2 + Z·cx/fx.
  const double z = 2.0, x = def.mount.x() + z;
  const double edge = -0.5 * def.baseline + z * def.intrinsics.cx / def.intrinsics.fx;
  EXPECT_EQ(look(def, {{x, edge - 0.01}}).detections.size(), 1u);
  EXPECT_EQ(look(def, {{x, edge + 0.01}}).detections.size(), 0u);
}

TEST(StereoCamera, SeesBallsAnywhereInTheImageWithAnOffCentrePrincipalPoint) {
  StereoCameraDef def = exactCamera();
  def.pitch = 0.0;
  def.height = kR;
  def.mount = {0.25, 0.0};
  def.intrinsics.cx = 200.0;  // the image reaches 440 px right of the principal point
  // A ball to the right of the axis at u ≈ 527 in both images.
  const double z = 2.0, u = 527.0;
  const double y = -(u - def.intrinsics.cx) / def.intrinsics.fx * z;
  const CameraFrame f = look(def, {{def.mount.x() + z, y}});
  ASSERT_EQ(f.detections.size(), 1u);
  EXPECT_NEAR(f.detections[0].u_left, u + def.intrinsics.fx * 0.5 * def.baseline / z, 1e-6);
}

TEST(StereoCamera, SeesNothingBeyondItsRange) {
  StereoCameraDef def = exactCamera();
  def.pitch = degToRad(5.0);
  EXPECT_EQ(look(def, {{def.max_range - 0.2, 0.0}}).detections.size(), 1u);
  EXPECT_EQ(look(def, {{def.max_range + 0.2, 0.0}}).detections.size(), 0u);
}

TEST(StereoCamera, PixelNoiseHasItsStandardDeviation) {
  StereoCameraDef def = exactCamera();
  def.pixel_noise = 0.5;
  StereoCamera exact(exactCamera(), plant::ChassisDef{}, kR), noisy(def, plant::ChassisDef{}, kR);
  const plant::Truth t = truthWith({{1.5, 0.1}});
  Rng rng(3);
  const double u0 = exact.sample(t, SimTime::zero(), rng).detections.at(0).u_left;
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double e = noisy.sample(t, SimTime::zero(), rng).detections.at(0).u_left - u0;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.5, 0.025);
}

TEST(StereoCamera, MissesGrowWithDistance) {
  StereoCameraDef def = exactCamera();
  def.pitch = degToRad(10.0);
  def.miss_near = 0.05;
  def.miss_far = 0.6;
  StereoCamera cam(def, plant::ChassisDef{}, kR);
  const plant::Truth near = truthWith({{1.0, 0.0}}), far = truthWith({{4.5, 0.0}});
  Rng rng(4);
  int seen_near = 0, seen_far = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    seen_near += !cam.sample(near, SimTime::zero(), rng).detections.empty();
    seen_far += !cam.sample(far, SimTime::zero(), rng).detections.empty();
  }
  auto expected = [&](double x) {
    const double range = std::hypot(x - def.mount.x(), def.height - kR) / def.max_range;
    return 1.0 - (def.miss_near + (def.miss_far - def.miss_near) * range * range);
  };
  EXPECT_NEAR(static_cast<double>(seen_near) / n, expected(1.0), 0.02);
  EXPECT_NEAR(static_cast<double>(seen_far) / n, expected(4.5), 0.03);
  EXPECT_GT(seen_near, seen_far);
}

TEST(StereoCamera, GhostsAppearAtTheirRateAndNameNoBall) {
  StereoCameraDef def = exactCamera();
  def.ghost_rate = 0.5;
  StereoCamera cam(def, plant::ChassisDef{}, kR);
  const plant::Truth empty = truthWith({});
  Rng rng(5);
  int ghosts = 0;
  const int n = 8000;
  for (int i = 0; i < n; ++i)
    for (const CameraDetection& d : cam.sample(empty, SimTime::zero(), rng).detections) {
      ++ghosts;
      EXPECT_EQ(d.truth_id, plant::kNoBall);
      EXPECT_GE(d.u_right, 0.0);
      EXPECT_LT(d.u_left, def.intrinsics.width);
    }
  EXPECT_NEAR(static_cast<double>(ghosts) / n, 0.5, 0.03);
}

TEST(StereoCamera, ClutterIsConsistentWithTheFloorInBothImagesAndNamesNoBall) {
  StereoCameraDef def = exactCamera();
  def.pitch = 0.0;  // then v is the same in both images and the disparity gives the depth directly
  def.clutter_rate = 2.0;
  StereoCamera cam(def, plant::ChassisDef{}, kR);
  Rng rng(9);
  int n = 0;
  for (int i = 0; i < 2000; ++i)
    for (const CameraDetection& d : cam.sample(truthWith({}), SimTime::zero(), rng).detections) {
      ++n;
      EXPECT_EQ(d.truth_id, plant::kNoBall);
      EXPECT_NEAR(d.v_left, d.v_right, 1e-9);
      // A point at ball height on the floor: its image row and its disparity agree on the depth.
      const double depth = def.intrinsics.fx * def.baseline / (d.u_left - d.u_right);
      const double drop = def.height - kR;  // m below the optical centre
      EXPECT_NEAR(d.v_left, def.intrinsics.cy + def.intrinsics.fy * drop / depth, 1e-6);
    }
  EXPECT_GT(n, 1000);  // about 2 per frame, less those off the image
}

// The detection's world point: its depth from the disparity, its bearing from the column, for a
// level camera on a robot at `pose` (distortion off).
Eigen::Vector2d worldOf(const StereoCameraDef& def, const CameraDetection& d, const Pose2& pose) {
  const double depth = def.intrinsics.fx * def.baseline / (d.u_left - d.u_right);
  const double lateral = -((d.u_left + d.u_right) / 2 - def.intrinsics.cx) * depth / def.intrinsics.fx;
  return pose.toWorld(def.mount + Eigen::Vector2d{depth, lateral});
}

TEST(StereoCamera, AGlintIsSeenAtOneFloorPointForItsFramesWhileTheRobotMovesThenNeverAgain) {
  StereoCameraDef def = exactCamera();
  def.pitch = 0.0;
  def.glint_rate = 0.02;
  def.glint_frames = 3;
  StereoCamera cam(def, plant::ChassisDef{}, kR);
  Rng rng(4);
  plant::Truth truth = truthWith({});
  std::vector<std::vector<Eigen::Vector2d>> seen;  // per frame, the world points
  for (int i = 0; i < 3000; ++i) {
    truth.chassis.pose = {{0.01 * i, 0.0}, 0.001 * i};  // driving and turning: the image moves
    seen.emplace_back();
    for (const CameraDetection& d : cam.sample(truth, SimTime::zero(), rng).detections) {
      EXPECT_EQ(d.truth_id, plant::kNoBall);
      seen.back().push_back(worldOf(def, d, truth.chassis.pose));
    }
  }
  // Each glint: the same world point (to the camera's sub-millimetre rounding) in at most 3
  // consecutive frames, and not in the frame after them.
  int glints = 0, repeats = 0;
  for (std::size_t f = 0; f + 1 < seen.size(); ++f)
    for (const Eigen::Vector2d& p : seen[f]) {
      const bool before = f > 0 && std::any_of(seen[f - 1].begin(), seen[f - 1].end(), [&](auto& q) { return (q - p).norm() < 1e-6; });
      if (before) continue;  // counted at its first frame
      ++glints;
      std::size_t run = 1;
      while (f + run < seen.size() &&
             std::any_of(seen[f + run].begin(), seen[f + run].end(), [&](auto& q) { return (q - p).norm() < 1e-6; }))
        ++run;
      EXPECT_LE(run, 3u);
      repeats += run >= 2 ? 1 : 0;
    }
  EXPECT_GT(glints, 30);          // about 0.02 x 3000 = 60, less those born out of the image
  EXPECT_GT(repeats, glints / 2);  // most are seen again at their place
  // Without glints the camera's random stream is the one it always had.
  StereoCameraDef plain = exactCamera();
  plain.ghost_rate = 0.5;
  StereoCameraDef with = plain;
  with.glint_rate = 0.0;
  Rng a(7), b(7);
  StereoCamera ca(plain, plant::ChassisDef{}, kR), cb(with, plant::ChassisDef{}, kR);
  EXPECT_EQ(ca.sample(truthWith({{1.0, 0.0}}), SimTime::zero(), a).detections.size(),
            cb.sample(truthWith({{1.0, 0.0}}), SimTime::zero(), b).detections.size());
  EXPECT_EQ(a.next(), b.next());
}

TEST(StereoCamera, ReportsAtMostItsCapMostConfidentFirst) {
  StereoCameraDef def = exactCamera();
  def.max_detections = 5;
  std::vector<Eigen::Vector2d> balls;
  for (int i = 0; i < 30; ++i) balls.push_back({0.8 + 0.12 * i, (i % 2 ? 0.3 : -0.3) * (1 + 0.05 * i)});
  const CameraFrame f = look(def, balls);
  ASSERT_EQ(f.detections.size(), 5u);
  for (std::size_t i = 1; i < f.detections.size(); ++i)
    EXPECT_GE(f.detections[i - 1].confidence, f.detections[i].confidence);
}

TEST(StereoCamera, RejectsACameraInsideTheBody) {
  StereoCameraDef def;
  def.height = 0.1;
  EXPECT_THROW(StereoCamera(def, plant::ChassisDef{}, kR), ConfigError);
}

}  // namespace
}  // namespace hil::sensors
