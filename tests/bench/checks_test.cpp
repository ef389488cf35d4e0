// Each check against hand-made frame sequences: it passes a well-behaved sequence and fails the
// misbehaviour it exists for, with evidence naming the time and the frame.
#include "bench/checks/check_list.hpp"

#include <gtest/gtest.h>

#include "bench/realtime_pacer.hpp"
#include "common/error.hpp"
#include "tests/bench/check_feed.hpp"

namespace hil::bench {
namespace {

using fwif::Group;
using test_feed::Feed;
using test_feed::mentions;

TEST(Checks, CyclesPassOnTimeAndFailAMotorCommandEvery8ms) {
  Feed ok;
  auto good = makeCheck(CycleCheckDef{}, ok.context());
  ok.healthy(*good, SimTime::s(2));
  EXPECT_TRUE(good->finish(SimTime::s(2), false).passed());
  Feed late;
  auto bad = makeCheck(CycleCheckDef{}, late.context());
  late.healthy(*bad, SimTime::s(2), SimTime::ms(8));
  const CheckResult r = bad->finish(SimTime::s(2), false);
  EXPECT_FALSE(r.passed());
  ASSERT_FALSE(r.evidence.empty());
  EXPECT_NE(r.evidence[0].what.find("WHEEL_CMD interval 8.000 ms"), std::string::npos) << r.evidence[0].what;
  EXPECT_EQ(r.evidence[0].t, SimTime::ms(8));
  EXPECT_EQ(r.evidence[0].frame.substr(0, 4), "080#");
}

TEST(Checks, CyclesFailASkippedHeartbeat) {
  Feed f;
  auto c = makeCheck(CycleCheckDef{}, f.context());
  f.add(Group::FwState, {4, 1, 0, 0, 0, 0});
  f.at(*c, SimTime::ms(100));
  f.add(Group::FwState, {4, 3, 0, 0, 0, 0});
  f.at(*c, SimTime::ms(200));
  const CheckResult r = c->finish(SimTime::ms(200), false);
  EXPECT_TRUE(mentions(r, "heartbeat 1 -> 3"));
}

TEST(Checks, CommandsFailAnOutOfRangeWheelTargetAndAJumpInTurnRate) {
  Feed f;
  auto c = makeCheck(CommandCheckDef{}, f.context());
  f.add(Group::WheelCmd, {50.0, 50.0, 0});
  f.at(*c, SimTime::ms(0));
  f.add(Group::WheelCmd, {50.0, 500.0, 0});
  f.at(*c, SimTime::ms(5));
  const CheckResult r = c->finish(SimTime::ms(5), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "wheel target 50.0 / 500.0 rpm beyond 200.0"));
  EXPECT_TRUE(mentions(r, "angular acceleration"));
  Feed g;
  auto smooth = makeCheck(CommandCheckDef{}, g.context());
  g.healthy(*smooth, SimTime::s(1));
  EXPECT_TRUE(smooth->finish(SimTime::s(1), false).passed());
}

TEST(Checks, ServeFailsWhenStartedAwayFromTheClearingPoint) {
  Feed f;
  auto c = makeCheck(ServeCheckDef{}, f.context());
  f.truth.chassis.pose.position = {3.0, 3.0};
  f.truth.storage.in_track = 8;
  f.add(Group::MechCmd, {0, 1, 1, 1, 0});
  f.at(*c, SimTime::s(10));
  f.truth.storage.in_track = 0;
  f.add(Group::MechCmd, {1, 1, 0, 0, 0});
  f.at(*c, SimTime::s(14));
  const CheckResult r = c->finish(SimTime::s(15), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "serve started 4.24 m from the clearing point"));
  EXPECT_EQ(r.evidence[0].t, SimTime::s(10));
}

TEST(Checks, ServeFailsWhenItNeverStopsAndWhenTheFeedRunsOnAnEmptyStorage) {
  Feed f;
  auto c = makeCheck(ServeCheckDef{}, f.context());
  f.truth.storage.in_track = 3;
  f.add(Group::MechCmd, {0, 1, 1, 1, 0});
  f.at(*c, SimTime::s(10));
  f.truth.storage.in_track = 0;
  for (int k = 1; k <= 60; ++k) f.at(*c, SimTime::s(10) + SimTime::ms(500 * k));
  const CheckResult r = c->finish(SimTime::s(40), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "never ended"));
  EXPECT_TRUE(mentions(r, "feed rod running on an empty storage"));
}

TEST(Checks, ServePassesAGoodCycleAndFailsWhenCollectingDoesNotResume) {
  Feed f;
  auto c = makeCheck(ServeCheckDef{}, f.context());
  f.truth.storage.in_track = 8;
  f.add(Group::MechCmd, {0, 1, 1, 1, 0});
  f.at(*c, SimTime::s(10));
  f.truth.storage.in_track = 0;
  f.add(Group::MechCmd, {0, 1, 0, 0, 0});
  f.at(*c, SimTime::s(15));
  f.truth.floor.push_back({});  // a ball left on the floor, and the brush stays off
  f.at(*c, SimTime::s(40));
  const CheckResult r = c->finish(SimTime::s(40), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "no collecting within"));
  EXPECT_EQ(r.evidence.size(), 1u);  // the serve itself was fine
}

// Serving from 10 s, the track empty from 12 s, the serve stopped at `stop`.
CheckResult serveStoppedAt(SimTime stop, const BenchLateness* bench = nullptr) {
  Feed f;
  f.bench = bench;
  auto c = makeCheck(ServeCheckDef{}, f.context());
  f.truth.storage.in_track = 8;
  f.add(Group::MechCmd, {0, 1, 1, 1, 0});
  f.at(*c, SimTime::s(10));
  f.truth.storage.in_track = 0;
  f.at(*c, SimTime::s(12));
  f.add(Group::MechCmd, {0, 1, 0, 0, 0});
  f.at(*c, stop);
  return c->finish(stop, false);
}

TEST(Checks, ServeFailsWhenItStopsLongAfterTheTrackEmptiedUnlessTheBenchWasLateMeanwhile) {
  const CheckResult on_time = serveStoppedAt(SimTime::ms(13500));
  EXPECT_TRUE(on_time.passed()) << on_time.summary;
  EXPECT_DOUBLE_EQ(on_time.metrics.at("stop_latency_s"), 1.5);
  const CheckResult late = serveStoppedAt(SimTime::s(15));  // 3 s: over the 2.5 s budget
  EXPECT_TRUE(late.failed());
  EXPECT_TRUE(mentions(late, "serve stopped 3.000 s after the track emptied at 12.000 s"));
  const BenchLateness stalled({{SimTime::s(13), SimTime::ms(13200), SimTime::ms(200)}});
  const CheckResult excused = serveStoppedAt(SimTime::s(15), &stalled);
  EXPECT_EQ(excused.status, CheckStatus::Inconclusive) << excused.summary;
}

TEST(Checks, LatencyFailsWhenSensorFramesGoUnanswered) {
  Feed f;
  auto c = makeCheck(LatencyCheckDef{}, f.context());
  f.at(*c, SimTime::ms(0), 3);
  f.at(*c, SimTime::ms(15), 0);
  f.add(Group::WheelCmd, {0, 0, 0});
  f.at(*c, SimTime::ms(20));
  const CheckResult r = c->finish(SimTime::ms(20), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "no wheel command for 0.020 s"));
}

TEST(Checks, EstimatorFailsAPoseFarFromTheTruth) {
  Feed f;
  auto c = makeCheck(EstimatorCheckDef{}, f.context());
  f.add(Group::FwState, {2, 0, 0, 0, 0, 0});
  f.add(Group::PoseEst, {1.0, 0.0, 0.0, 0.0});
  f.at(*c, SimTime::s(2));
  const CheckResult r = c->finish(SimTime::s(2), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "pose error 1.000 m"));
  EXPECT_NEAR(r.metrics.at("mean_m"), 1.0, 1e-3);
}

TEST(Checks, SafetyFailsACollisionAndMotionAfterStandby) {
  Feed f;
  auto c = makeCheck(SafetyCheckDef{}, f.context());
  plant::PlantEvent hit;
  hit.kind = plant::EventKind::CollisionBegin;
  hit.time = SimTime::s(3);
  hit.speed = 0.4;
  f.events.push_back(hit);
  f.at(*c, SimTime::s(3));
  f.add(Group::FwState, {7, 0, 0, 0, 0, 0});
  f.at(*c, SimTime::s(5));
  f.truth.chassis.velocity = {0.3, 0.0};
  f.at(*c, SimTime::s(7));
  const CheckResult r = c->finish(SimTime::s(7), false);
  EXPECT_TRUE(mentions(r, "collision with wall"));
  EXPECT_TRUE(mentions(r, "moving at 0.300 m/s, turning at 0.000 rad/s after Standby"));
}

TEST(Checks, MissionCountsABallCollectedTwiceOnce) {
  Feed f;
  auto c = makeCheck(MissionCheckDef{}, f.context());
  f.truth.floor.resize(2);
  f.at(*c, SimTime::zero());
  plant::PlantEvent cap;
  cap.kind = plant::EventKind::BallCaptured;
  cap.ball = 7;
  f.events = {cap, cap};  // served out of the bin, fetched again
  f.at(*c, SimTime::s(10));
  const CheckResult r = c->finish(SimTime::s(10), false);
  EXPECT_EQ(r.metrics.at("collected"), 1.0);
  EXPECT_TRUE(mentions(r, "1 of 2 balls collected"));
}

TEST(Checks, ProtocolFailsUndecodableFirmwareFrames) {
  Feed f;
  auto c = makeCheck(ProtocolCheckDef{}, f.context());
  fwif::CanFrame junk;
  junk.id = 0x7A0;
  junk.len = 8;
  const fwif::CanFrame* bad[] = {&junk};
  c->observe({SimTime::s(1), f.truth, {}, {}, {}, bad, {}, f.state});
  const CheckResult r = c->finish(SimTime::s(1), false);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.evidence.at(0).frame, "7A0#0000000000000000");
}

TEST(Checks, LoopTimeFailsASlowLoopAndOverruns) {
  Feed f;
  auto c = makeCheck(LoopTimeCheckDef{}, f.context());
  f.add(Group::LoopTiming, {100, 3000, 2, 10});
  f.at(*c, SimTime::s(1));
  const CheckResult r = c->finish(SimTime::s(1), false);
  EXPECT_TRUE(mentions(r, "loop took 3000 us"));
  EXPECT_TRUE(mentions(r, "2 overruns"));
}

TEST(Checks, LoopTimeReportsAMaximumAtTheSignalsLimitAsAtLeastThat) {
  Feed f;
  auto c = makeCheck(LoopTimeCheckDef{}, f.context());
  f.add(Group::LoopTiming, {65535, 65535, 60, 10});  // robot.dbc's MaxLoopUs is 16 bits: saturated
  f.at(*c, SimTime::s(1));
  const CheckResult r = c->finish(SimTime::s(1), false);
  EXPECT_TRUE(mentions(r, "loop took >=65535 us"));
  EXPECT_NE(r.summary.find("max loop >=65535 us"), std::string::npos) << r.summary;
}

// loop_time over one LOOP_TIMING and then each KERNEL_TIMING report, 100 ms apart.
CheckResult loopTimeWithKernels(const fwif::GroupValues& loop, std::initializer_list<fwif::GroupValues> kernels) {
  Feed f;
  auto c = makeCheck(LoopTimeCheckDef{}, f.context());
  f.add(Group::LoopTiming, loop);
  SimTime t;
  for (const fwif::GroupValues& k : kernels) {
    f.add(Group::KernelTiming, k);
    f.at(*c, t += SimTime::ms(100));
  }
  return c->finish(t, false);
}

TEST(Checks, LoopTimeReportsTheKernelsMaximaOverAllReportsWithoutJudgingThem) {
  // After a reset the firmware's maxima start again; a kernel far over any loop still passes.
  const CheckResult r = loopTimeWithKernels({100, 400, 0, 10}, {{900, 960, 2100, 2150}, {900, 950, 0, 60000}});
  EXPECT_TRUE(r.passed()) << r.summary;
  EXPECT_NE(r.summary.find("estimator 960, NN-PID 60000 cycles"), std::string::npos) << r.summary;
  EXPECT_NE(r.summary.find("not budgeted"), std::string::npos) << r.summary;
  EXPECT_EQ(r.metrics.at("estimator_max_cycles"), 960.0);
  EXPECT_EQ(r.metrics.at("network_max_cycles"), 60000.0);
}

TEST(Checks, LoopTimeSaysKernelsAtZeroCyclesWereNotMeasured) {
  const CheckResult r = loopTimeWithKernels({0, 0, 0, 10}, {{0, 0, 0, 0}});
  EXPECT_NE(r.summary.find("kernels not measured in lockstep"), std::string::npos) << r.summary;
}

TEST(Checks, MissionMeasuresTheRouteInCollectionOrderAndTheTimeLimit) {
  Feed f;
  MissionCheckDef def;
  def.min_speed_rate = 0.0;  // the robot is put at the capture points, not driven there
  auto c = makeCheck(def, f.context());
  f.truth.floor.resize(2);
  f.at(*c, SimTime::zero());
  plant::PlantEvent cap;
  cap.kind = plant::EventKind::BallCaptured;
  cap.where = {3.0, 4.0};
  cap.ball = 1;
  f.events.push_back(cap);
  cap.where = {3.0, 0.0};
  cap.ball = 2;
  f.events.push_back(cap);
  f.truth.captured = 2;
  f.truth.chassis.pose.position = {3.0, 0.0};
  f.at(*c, SimTime::s(30));
  f.add(Group::MechCmd, {0, 1, 1, 1, 0});  // serve: the trip closes at the clearing point
  f.at(*c, SimTime::s(31));
  f.add(Group::MechCmd, {0, 0, 0, 0, 0});
  f.truth.cleared = 2;
  f.truth.floor.clear();
  f.at(*c, SimTime::s(40));
  const CheckResult r = c->finish(SimTime::s(40), false);
  EXPECT_NEAR(r.metrics.at("route_m"), 5.0 + 4.0 + 3.0, 1e-9);       // 0 → (3,4) → (3,0) → 0
  EXPECT_NEAR(r.metrics.at("t_limit_s"), 2.0 * 12.0 / 0.5, 1e-9);    // eq. 21
  EXPECT_NEAR(r.metrics.at("t_s"), 31.0, 1e-9);                      // 40 s less the serve from 31 to 40 s
  EXPECT_TRUE(r.passed()) << r.summary;
}

TEST(CheckList, MakesEveryEnabledCheckInListOrderWithTheNameItsBudgetsAreReadUnder) {
  Feed f;
  ChecksDef defs;
  defs.get<LatencyCheckDef>().enabled = false;
  std::vector<std::string> names;
  for (auto& c : defs.make(f.context())) names.push_back(c->finish(SimTime::zero(), true).name);
  EXPECT_EQ(names, (std::vector<std::string>{"commands", "cycles", "serve", "mission", "route", "state", "storage", "estimator", "map",
                                              "safety", "loop_time", "protocol"}));
  defs.get<MissionCheckDef>().v0 = -1.0;
  try {
    defs.validate("checks");
    FAIL() << "a negative v0 passed";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "checks.mission.v0");
  }
}

}  // namespace
}  // namespace hil::bench
