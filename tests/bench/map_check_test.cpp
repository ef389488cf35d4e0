// The map check (bench/checks/map_check.cpp): it passes the reference firmware's map on a real
// run, fails ghosts and biased entries in hand-made MAP_BALL streams, judges entries relative
// to the firmware's own pose estimate, and says when there was nothing to judge.
#include "bench/checks/map_check.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "bench/checks/check_list.hpp"
#include "bench/run.hpp"
#include "common/error.hpp"
#include "common/pose.hpp"
#include "tests/bench/check_feed.hpp"

namespace hil::bench {
namespace {

using fwif::Group;
using test_feed::Feed;
using test_feed::mentions;

// One stop at which the firmware reports its estimate and one map entry (in the estimate's
// frame, as MAP_BALL carries it), seen `age_s` ago.
void report(Feed& f, Check& c, SimTime t, const Pose2& estimate, const Eigen::Vector2d& entry, bool confirmed = true,
            double age_s = 0.1) {
  fwif::views::PoseEst pose;
  pose.x = estimate.position.x();
  pose.y = estimate.position.y();
  pose.heading = estimate.heading;
  f.add(Group::PoseEst, pose.values());
  fwif::views::MapBall m;
  m.x = entry.x();
  m.y = entry.y();
  m.index = 0;
  m.count = 1;
  m.confirmed = confirmed;
  m.sightings = 12;
  m.age = age_s;
  f.add(Group::MapBall, m.values());
  f.at(c, t);
}

// A robot at (1, 0) facing north-east and one ball 2 m ahead of it.
void oneBall(Feed& f) {
  f.truth.chassis.pose = Pose2{{1.0, 0.0}, 0.785398};
  f.truth.floor = {plant::FloorBall{.id = 7, .position = f.truth.chassis.pose.toWorld({2.0, 0.0})}};
}

TEST(MapCheck, PassesTheReferenceFirmwaresMapOnTheSmokeRun) {
  const Scenario s = loadScenario(std::string(HIL_SOURCE_DIR) + "/bench/scenarios/smoke.yaml");
  const RunResult r = runScenario(s, {});
  for (const CheckResult& c : r.checks) {
    if (c.name != MapCheckDef::kName) continue;
    EXPECT_TRUE(c.passed()) << c.summary;
    EXPECT_GT(c.metrics.at("judged"), 100.0) << c.summary;
    EXPECT_EQ(c.metrics.at("ghosts"), 0.0) << c.summary;
    return;
  }
  FAIL() << "no map check in the run";
}

TEST(MapCheck, FailsAConfirmedEntryWithNoTrueBallNearAndNamesTheTimeEntryAndPosition) {
  Feed f;
  oneBall(f);
  auto c = makeCheck(MapCheckDef{}, f.context());
  const Pose2 estimate = f.truth.chassis.pose;
  report(f, *c, SimTime::s(3), estimate, estimate.toWorld({2.0, 0.0}));  // the ball
  report(f, *c, SimTime::s(4), estimate, estimate.toWorld({1.5, 1.0}));  // nothing there
  const CheckResult r = c->finish(SimTime::s(5), false);
  EXPECT_FALSE(r.passed());
  ASSERT_EQ(r.evidence.size(), 1u);
  EXPECT_EQ(r.evidence[0].t, SimTime::s(4));
  EXPECT_TRUE(mentions(r, "ghost: entry 0 at (1.354, 1.768) m, 1.50 m ahead and 1.00 m left")) << r.evidence[0].what;
  EXPECT_EQ(r.evidence[0].frame.substr(0, 4), "330#");
  EXPECT_EQ(r.metrics.at("ghosts"), 1.0);
}

TEST(MapCheck, FailsEntriesMappedConsistentlyToTheSideOfTheirBall) {
  MapCheckDef def;
  def.mean = 0.06;
  def.max = 0.25;
  def.bias = 0.03;
  Feed f;
  oneBall(f);
  auto c = makeCheck(def, f.context());
  const Pose2 estimate = f.truth.chassis.pose;
  for (int k = 0; k < 50; ++k)  // 5 cm to the left: within the mean budget, not within the bias budget
    report(f, *c, SimTime::ms(20 * k), estimate, estimate.toWorld({2.0, 0.05}));
  const CheckResult r = c->finish(SimTime::s(1), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "map bias 0.050 m (0.000 m forward, 0.050 m left")) << r.summary;
  EXPECT_FALSE(mentions(r, "mean map error"));
  EXPECT_NEAR(r.metrics.at("mean_m"), 0.05, 1e-3);
}

constexpr double kLefts[] = {-1.0, -0.5, 0.0, 0.5, 1.0};  // m

// A robot at (1, 0) facing north-east, five balls 2 m ahead of it at kLefts to its left, and
// `reports` MAP_BALL entries cycling over them, each placed 5 % closer to the robot's centreline
// than its ball (a distortion applied instead of removed). Returns the map check's result.
CheckResult shrunkMap(int reports) {
  Feed f;
  const Pose2 pose{{1.0, 0.0}, std::numbers::pi / 4};
  f.truth.chassis.pose = pose;
  for (int i = 0; i < 5; ++i)
    f.truth.floor.push_back(plant::FloorBall{.id = static_cast<plant::BallId>(i), .position = pose.toWorld({2.0, kLefts[i]})});
  auto c = makeCheck(MapCheckDef{}, f.context());
  for (int k = 0; k < reports; ++k) report(f, *c, SimTime::ms(20 * k), pose, pose.toWorld({2.0, 0.95 * kLefts[k % 5]}));
  return c->finish(SimTime::ms(20 * reports), false);
}

// The shrunk map from 150 reports: every error is at most 5 cm and the mean error vector is
// zero, so only the scale budget sees it.
TEST(MapCheck, FailsAMapShrunkAcrossTheViewThatMeanAndBiasBothPass) {
  const CheckResult r = shrunkMap(150);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "map lateral scale error -0.050 m/m: the map is shrunk by 5.0 % across the view (150 entries)")) << r.summary;
  EXPECT_FALSE(mentions(r, "map bias"));
  EXPECT_FALSE(mentions(r, "mean map error"));
  // Every ball is 2 m ahead: no depth spread, so no depth scale, and the summary says why.
  EXPECT_NE(r.summary.find("scale error depth not judged (offsets spread 0.00 m, less than 0.3 m), -0.050 lateral"), std::string::npos)
      << r.summary;
  EXPECT_EQ(r.metrics.count("depth_scale"), 0u);
  EXPECT_NEAR(r.metrics.at("lateral_scale"), -0.05, 1e-6);
}

// The same shrunk map from 60 reports: too few entries for a slope to mean anything.
TEST(MapCheck, LeavesTheScaleUnjudgedOverTooFewEntriesAndSaysSo) {
  const CheckResult r = shrunkMap(60);
  EXPECT_TRUE(r.passed()) << r.summary;
  EXPECT_NE(r.summary.find("lateral not judged (60 entries, fewer than 100)"), std::string::npos) << r.summary;
  EXPECT_EQ(r.metrics.count("lateral_scale"), 0u);
}

TEST(MapCheck, JudgesEntriesRelativeToTheFirmwaresOwnPoseEstimate) {
  Feed f;
  oneBall(f);
  auto c = makeCheck(MapCheckDef{}, f.context());
  // The estimate is 0.5 m and 0.1 rad off; the entry sits where the ball is as seen from it.
  const Pose2 estimate{f.truth.chassis.pose.position + Eigen::Vector2d{0.3, -0.4}, f.truth.chassis.pose.heading + 0.1};
  for (int k = 0; k < 50; ++k) report(f, *c, SimTime::ms(20 * k), estimate, estimate.toWorld({2.0, 0.0}));
  const CheckResult r = c->finish(SimTime::s(1), false);
  EXPECT_TRUE(r.passed()) << (r.evidence.empty() ? r.summary : r.evidence[0].what);
  EXPECT_NEAR(r.metrics.at("max_m"), 0.0, 2e-3);
}

TEST(MapCheck, ExcusesAnEntryOfABallJustCapturedAndLeavesStaleAndTentativeEntriesUnjudged) {
  Feed f;
  f.truth.chassis.pose = Pose2{{0.0, 0.0}, 0.0};
  auto c = makeCheck(MapCheckDef{}, f.context());
  f.events.push_back({.time = SimTime::s(2), .kind = plant::EventKind::BallCaptured, .ball = 3, .where = {0.2, 0.0}});
  report(f, *c, SimTime::s(2), f.truth.chassis.pose, {0.25, 0.0});                      // captured: not a ghost
  report(f, *c, SimTime::s(4), f.truth.chassis.pose, {0.25, 0.0});                      // 2 s after: a ghost
  report(f, *c, SimTime::s(5), f.truth.chassis.pose, {3.0, 3.0}, true, 5.0);            // unseen for 5 s
  report(f, *c, SimTime::s(6), f.truth.chassis.pose, {3.0, 3.0}, false);                // tentative
  const CheckResult r = c->finish(SimTime::s(7), false);
  EXPECT_EQ(r.metrics.at("ghosts"), 1.0);
  ASSERT_EQ(r.evidence.size(), 1u);
  EXPECT_EQ(r.evidence[0].t, SimTime::s(4));
  EXPECT_EQ(r.metrics.at("judged"), 0.0);
}

TEST(MapCheck, SaysNotJudgedWhenTheFirmwareSendsNoMapBallOrNoConfirmedEntry) {
  Feed silent;
  auto c = makeCheck(MapCheckDef{}, silent.context());
  for (SimTime t; t < SimTime::s(2); t += SimTime::ms(20)) {
    fwif::views::PoseEst pose;
    silent.add(Group::PoseEst, pose.values());
    silent.at(*c, t);
  }
  const CheckResult r = c->finish(SimTime::s(2), false);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.summary, "not judged: no MAP_BALL from the firmware");
  Feed empty;  // MAP_BALL with Count 0 throughout
  auto e = makeCheck(MapCheckDef{}, empty.context());
  empty.healthy(*e, SimTime::s(2));
  const CheckResult re = e->finish(SimTime::s(2), false);
  EXPECT_TRUE(re.passed());
  EXPECT_EQ(re.summary, "100 MAP_BALL, not judged: no confirmed entry seen within 1.000 s");
}

TEST(MapCheck, RefusesBudgetsThatCannotBeMetNamingTheKey) {
  ChecksDef defs;
  defs.get<MapCheckDef>().ghost_radius = 0.0;
  try {
    defs.validate("checks");
    FAIL() << "a zero ghost_radius passed";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "checks.map.ghost_radius");
  }
  defs.get<MapCheckDef>() = MapCheckDef{};
  defs.get<MapCheckDef>().max = 0.01;
  EXPECT_THROW(defs.validate("checks"), ConfigError);
}

}  // namespace
}  // namespace hil::bench
