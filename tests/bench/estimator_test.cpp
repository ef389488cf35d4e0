// The estimator check and its reference estimator: the reference tracks the truth on a real
// closed-loop run and is not fooled by wheels spinning against a wall; the check passes an
// estimate that follows the truth and fails one with a heading offset and one that follows the
// GNSS receiver's noise. The synthetic runs feed the bench's own sensor models and frame encoder
// with a made-up truth (a circle, a wall), so the reference sees what a firmware would be sent.
#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "bench/checks/estimator_check.hpp"
#include "bench/reference_estimator.hpp"
#include "bench/run.hpp"
#include "bench/sensor_frames.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace hil::bench {
namespace {

using fwif::Group;

constexpr double kCircleRadius = 2.0;  // m
constexpr double kSpeed = 0.4;         // m/s
constexpr SimTime kStop = SimTime::ms(5);        // the closed loop's stop period (the encoders' rate)
constexpr SimTime kPosePeriod = SimTime::ms(20); // POSE_EST's cycle time in robot.dbc
constexpr SimTime kBoot = SimTime::s(1);         // the firmware reports from here on, as after its Boot

// What the firmware reports at a stop, given the truth and the latest GNSS fix (ENU, m).
using PoseStream = std::function<Pose2(const Pose2& truth, const Eigen::Vector2d& gnss)>;

// The robot on a circle about the origin, counter-clockwise, with its wheels turning to match.
plant::Truth onCircle(SimTime t, const plant::PlantDef& plant) {
  plant::Truth truth;
  truth.time = t;
  const double w = kSpeed / kCircleRadius, a = w * t.toSeconds();
  truth.chassis.pose = {{kCircleRadius * std::cos(a), kCircleRadius * std::sin(a)}, wrapAngle(a + 0.5 * kPi)};
  truth.chassis.yaw_rate = w;
  truth.chassis.velocity_body = {kSpeed, 0.0};
  truth.chassis.velocity = kSpeed * truth.chassis.pose.forward();
  truth.chassis.accel_body = {0.0, kSpeed * w};  // centripetal
  const double half_track = 0.5 * plant.chassis.track_width;
  truth.wheels[plant::kLeft].angle = (kCircleRadius - half_track) * a / plant.chassis.wheel_radius;
  truth.wheels[plant::kRight].angle = (kCircleRadius + half_track) * a / plant.chassis.wheel_radius;
  return truth;
}

// Driving east at kSpeed into a wall at 5 s (stopped within 50 ms), then pushing against it with
// the wheels spinning at the same speed: the encoders count motion that is not there.
plant::Truth stuckAgainstAWall(SimTime t, const plant::PlantDef& plant) {
  constexpr double kHit = 5.0, kStopping = 0.05;  // s
  const double s = t.toSeconds();
  plant::Truth truth;
  truth.time = t;
  const double moved = kSpeed * std::min(s, kHit);
  truth.chassis.pose = {{moved, 0.0}, 0.0};
  if (s < kHit) truth.chassis.velocity_body = {kSpeed, 0.0};
  if (s >= kHit && s < kHit + kStopping) truth.chassis.accel_body = {-kSpeed / kStopping, 0.0};
  truth.wheels[plant::kLeft].angle = truth.wheels[plant::kRight].angle = kSpeed * s / plant.chassis.wheel_radius;
  return truth;
}

using Motion = plant::Truth (*)(SimTime, const plant::PlantDef&);

// Runs the check over `duration` of `motion` with the firmware reporting `stream`.
CheckResult drive(const PoseStream& stream, Motion motion = onCircle, SimTime duration = SimTime::s(60)) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  const plant::PlantDef plant;
  sensors::SensorSuiteDef def;
  def.enabled.camera = def.enabled.start_laser = def.enabled.end_laser = false;
  sensors::SensorSuite suite(def, plant, 7);
  const sensors::LocalTangentPlane plane(def.gnss.origin);
  auto check = makeCheck(EstimatorCheckDef{}, {cat, plant, def});
  FirmwareState state;
  state.state = fwif::views::FwState{};
  state.state->state = FirmwareState::State::Scan;
  std::vector<fwif::TimedFrame> to_firmware;
  std::vector<fwif::CanFrame> published, from_firmware;
  std::vector<DecodedFrame> decoded;
  Eigen::Vector2d gnss{0.0, 0.0};
  for (SimTime t = SimTime::ms(1); t <= duration; t += SimTime::ms(1)) {
    const plant::Truth truth = motion(t, plant);
    for (const sensors::SensorSample& s : suite.update(truth)) {
      if (const auto* fix = std::get_if<sensors::GnssFix>(&s)) gnss = plane.toEnu(fix->position).head<2>();
      published.clear();
      appendFrames(s, cat, published);
      for (const fwif::CanFrame& f : published) to_firmware.push_back({t, f});  // latched: each at its time
    }
    if (t.count() % kStop.count() != 0) continue;
    from_firmware.clear();
    decoded.clear();
    if (t >= kBoot && t.count() % kPosePeriod.count() == 0) {
      const Pose2 p = stream(truth.chassis.pose, gnss);
      fwif::views::PoseEst pose;
      pose.x = p.position.x();
      pose.y = p.position.y();
      pose.heading = p.heading;
      pose.speed = kSpeed;
      from_firmware.emplace_back();
      cat.encode(Group::PoseEst, pose.values(), from_firmware.back());
      decoded.push_back({Group::PoseEst, pose.values(), &from_firmware.back()});
    }
    check->observe({t, truth, {}, decoded, to_firmware, {}, {}, state});
    to_firmware.clear();
  }
  return check->finish(duration, false);
}

bool mentions(const CheckResult& r, const std::string& text) {
  for (const Evidence& e : r.evidence)
    if (e.what.find(text) != std::string::npos) return true;
  return false;
}

TEST(EstimatorCheck, PassesAnEstimateThatFollowsTheTruthAndReportsTheReferencesError) {
  const CheckResult r = drive([](const Pose2& truth, const Eigen::Vector2d&) { return truth; });
  EXPECT_TRUE(r.passed()) << r.summary;
  EXPECT_EQ(r.summary.find("not judged"), std::string::npos) << r.summary;  // the reference was there to compare
  EXPECT_GT(r.metrics.at("ref_mean_m"), 0.0);
  EXPECT_GT(r.metrics.at("windows"), 50.0);
}

TEST(EstimatorCheck, FailsAPoseStreamWithAHeadingOffset) {
  const CheckResult r = drive([](const Pose2& truth, const Eigen::Vector2d&) {
    return Pose2{truth.position, wrapAngle(truth.heading + 0.3)};
  });
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "mean heading error 0.3000 rad")) << r.summary;
  EXPECT_TRUE(mentions(r, "heading error 0.3000 rad")) << r.summary;
}

TEST(EstimatorCheck, FailsAStreamThatFollowsTheGnssNoise) {
  const CheckResult r = drive([](const Pose2& truth, const Eigen::Vector2d& gnss) { return Pose2{gnss, truth.heading}; });
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "motion RMS error")) << r.summary;
}

TEST(ReferenceEstimator, TellsWheelsSpinningAgainstAWallFromMotion) {
  const CheckResult r = drive([](const Pose2& truth, const Eigen::Vector2d&) { return truth; }, stuckAgainstAWall);
  // Believing the encoders would put it 0.4 m/s × 55 s = 22 m away by the end. The fixes hold
  // it within 1 m: their own error on this sensor seed (a raw fix 0.4 m off on average, mostly
  // the wandering bias) and the lag of telling slip from motion after the hit.
  EXPECT_LT(r.metrics.at("ref_max_m"), 1.0) << r.summary;
}

TEST(EstimatorCheck, RefusesAReferenceRatioBelowOneNamingTheKey) {
  EstimatorCheckDef def;
  def.ratio = 0.5;
  try {
    def.validate("checks.estimator");
    FAIL() << "accepted ratio 0.5";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("checks.estimator.ratio"), std::string::npos) << e.what();
  }
}

TEST(ReferenceEstimator, TracksTheTruthOnTheSmokeRunWithinTheSensorsSpread) {
  const Scenario s = loadScenario(HIL_SOURCE_DIR "/bench/scenarios/smoke.yaml");
  const RunResult r = runScenario(s, {{}, false});
  const CheckResult* est = nullptr;
  for (const CheckResult& c : r.checks)
    if (c.name == "estimator") est = &c;
  ASSERT_NE(est, nullptr);
  // Bounds from the sensors' own spreads: GNSS 0.18 m per axis (white and bias together; a raw
  // fix is 0.23 m from the truth on average), magnetometer 0.02 rad; the largest errors within
  // three times those. (Measured on this run: 0.15 m, 0.35 m, 0.009 rad, 0.017 rad.)
  EXPECT_LT(est->metrics.at("ref_mean_m"), 0.23) << est->summary;
  EXPECT_LT(est->metrics.at("ref_max_m"), 0.55) << est->summary;
  EXPECT_LT(est->metrics.at("ref_heading_mean_rad"), 0.02) << est->summary;
  EXPECT_LT(est->metrics.at("ref_heading_max_rad"), 0.06) << est->summary;
  // Its motion over 1 s windows follows the truth's to a few centimetres (measured 0.019 m).
  EXPECT_LT(est->metrics.at("ref_motion_rms_m"), 0.04) << est->summary;
}

}  // namespace
}  // namespace hil::bench
