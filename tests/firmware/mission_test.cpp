#include "firmware/core/mission.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "firmware/core/angles.hpp"

namespace fw {
namespace {

// A cycle counter that advances by a fixed step at each read: a kernel timed between two reads
// costs exactly one step.
struct SteppingClock final : CycleCounter {
  static constexpr std::uint32_t kStep = 100;
  std::uint32_t now = 0;
  std::uint32_t cycles() override { return now += kStep; }
  std::uint32_t cyclesPerMicrosecond() override { return 1; }
};

// The mission on an ideal robot: the commanded motion is integrated exactly, balls the mission
// collects from its map go into a track whose lasers read what a real track would, and the feed
// rod serves one ball per 0.5 s while the serve wheel turns.
struct Rig {
  RobotConfig c;
  BallMap map;
  std::unique_ptr<TrackMonitor> track;
  std::unique_ptr<GaScratch> ga = std::make_unique<GaScratch>();
  SteppingClock clock;
  std::unique_ptr<Mission> mission;
  Point pos;
  float yaw = 0.5f * kPi;
  std::uint64_t t = 0;
  int in_track = 0;
  std::uint64_t last_served = 0;
  MissionOutputs out;
  msg::Command command = msg::Command::None;
  bool start_laser_override = false;
  float start_override = 0.0f;
  bool end_laser_dead = false;
  int lose_next = 0;  // balls the mission's map collects that are pushed aside, not taken in

  explicit Rig(RobotConfig config) : c(config) {
    track = std::make_unique<TrackMonitor>(c.storage);
    mission = std::make_unique<Mission>(c, map, *track, *ga, clock);
  }
  void addBalls(std::initializer_list<Point> balls) {
    for (int k = 0; k < 3; ++k) {
      map.beginFrame();
      for (const Point& b : balls) map.observe(b, 1.0f, t);
      map.endFrame(t, [](Point) { return false; });
    }
  }
  float startRange() const {
    const float d = 2.0f * c.storage.ball_radius;
    return static_cast<float>(c.storage.track_capacity - in_track) * d + c.storage.start_gap;
  }
  void step() {
    const int before = map.collected();
    track->onStartRange(start_laser_override ? start_override : startRange(), true, t);
    if (!end_laser_dead) track->onEndRange(in_track > 0 ? 0.002f : 0.33f, true, t);
    out = mission->update({t, true, pos, yaw, command});
    command = msg::Command::None;
    for (int taken = map.collected() - before; taken > 0; --taken) {
      if (lose_next > 0) --lose_next;
      else ++in_track;
    }
    if (in_track > c.storage.track_capacity) in_track = c.storage.track_capacity;
    if (out.feed && out.serve_wheel && in_track > 0 && t - last_served >= 500000) {
      --in_track;
      last_served = t;
    }
    const float dt = 0.005f;
    yaw = wrapPi(yaw + out.motion.omega * dt);
    pos.x += out.motion.v * std::cos(yaw) * dt;
    pos.y += out.motion.v * std::sin(yaw) * dt;
    t += 5000;
  }
  bool runUntil(msg::State s, double seconds) {
    for (const std::uint64_t end = t + static_cast<std::uint64_t>(seconds * 1e6); t < end;) {
      step();
      if (mission->state() == s) return true;
    }
    return false;
  }
};

// How long the GA plans: its generations, a few per 5 ms cycle, and one cycle's slack.
double planSeconds(const RobotConfig& c) {
  return (c.mission.ga.generations / c.mission.plan_generations_per_cycle + 1) * 0.005;
}

RobotConfig noExploring() {
  RobotConfig c;
  c.mission.explore_points = 0;
  return c;
}

TEST(Mission, ScansPlansAndCollectsTheKnownBalls) {
  Rig rig(noExploring());
  rig.addBalls({{1.0f, 1.5f}, {-1.0f, 2.0f}, {0.5f, -1.5f}});
  ASSERT_TRUE(rig.runUntil(msg::State::Scan, 0.1));
  ASSERT_TRUE(rig.runUntil(msg::State::Plan, 10.0));
  ASSERT_TRUE(rig.runUntil(msg::State::Collect, planSeconds(rig.c)));
  EXPECT_GT(rig.mission->plannedTripLength(), 0.0f);
  ASSERT_TRUE(rig.runUntil(msg::State::Return, 60.0));
  EXPECT_EQ(rig.map.collected(), 3);
}

TEST(Mission, TimesEachNnPidEvaluationWithItsClock) {
  Rig rig(noExploring());
  rig.addBalls({{1.0f, 1.5f}});
  EXPECT_EQ(rig.mission->networkCost().max, 0u);  // nothing steered yet
  ASSERT_TRUE(rig.runUntil(msg::State::Collect, 10.0 + planSeconds(rig.c)));
  rig.step();  // steers towards the ball
  EXPECT_EQ(rig.mission->networkCost().last, SteppingClock::kStep);
  EXPECT_EQ(rig.mission->networkCost().max, SteppingClock::kStep);
}

TEST(Mission, ServesExactlyWhenFullAndOnlyAtTheClearingPoint) {
  RobotConfig c = noExploring();
  c.storage.trip_capacity = 10;  // the trip is longer than the track: only "full" ends it
  Rig rig(c);
  rig.addBalls({{0.6f, 1.0f}, {0.9f, 1.4f}, {1.2f, 1.8f}, {1.5f, 2.2f}, {1.8f, 2.6f}, {2.1f, 3.0f},
                {2.4f, 3.4f}, {2.7f, 3.8f}, {3.0f, 4.2f}, {3.3f, 4.6f}});
  std::uint64_t full_since = 0;
  bool returned = false;
  while (rig.t < 200000000 && rig.mission->state() != msg::State::Serve) {
    rig.step();
    if (rig.in_track >= rig.c.storage.track_capacity && full_since == 0) full_since = rig.t;
    if (rig.mission->state() == msg::State::Return && !returned) {
      returned = true;
      ASSERT_NE(full_since, 0u) << "returned before the track was full";
      EXPECT_GE(rig.t - full_since, rig.c.storage.full_debounce_us);
      EXPECT_LE(rig.t - full_since, rig.c.storage.full_debounce_us + 20000);
    }
    if (rig.out.feed || rig.out.serve_wheel) FAIL() << "serve motors on away from the clearing point";
  }
  ASSERT_EQ(rig.mission->state(), msg::State::Serve);
  EXPECT_TRUE(returned);
  // Served balls land serve_offset behind the robot: the landing point is the clearing point.
  const float land_x = rig.pos.x - rig.c.mission.serve_offset * std::cos(rig.yaw);
  const float land_y = rig.pos.y - rig.c.mission.serve_offset * std::sin(rig.yaw);
  EXPECT_LT(std::hypot(land_x, land_y), 0.15f);
  EXPECT_EQ(rig.map.confirmedCount(), 2);
  // Serve until the end laser says empty, then back to collecting the two left.
  bool fed = false;
  while (rig.t < 300000000 && rig.mission->state() == msg::State::Serve) {
    rig.step();
    EXPECT_EQ(rig.out.motion.v, 0.0f);
    fed = fed || rig.out.feed;
  }
  EXPECT_TRUE(fed);
  EXPECT_EQ(rig.in_track, 0);
  EXPECT_EQ(rig.mission->trip(), 1);
  ASSERT_TRUE(rig.runUntil(msg::State::Collect, planSeconds(rig.c))) << static_cast<int>(rig.mission->state());
  ASSERT_TRUE(rig.runUntil(msg::State::Serve, 120.0));
  ASSERT_TRUE(rig.runUntil(msg::State::Standby, 60.0))
      << static_cast<int>(rig.mission->state()) << " collected " << rig.map.collected() << " in track " << rig.in_track;
  EXPECT_EQ(rig.map.collected(), 10);
}

TEST(Mission, ABallDrivenOverButNeverTakenInStopsCountingOnceTheLaserHasSettled) {
  Rig rig(noExploring());
  rig.addBalls({{0.0f, 1.5f}, {0.0f, 4.5f}});
  rig.lose_next = 1;  // the nearer ball is pushed aside: the map counts it, the track never sees it
  ASSERT_TRUE(rig.runUntil(msg::State::Collect, 12.0));
  while (rig.map.collected() == 0 && rig.t < 60000000) rig.step();
  ASSERT_EQ(rig.map.collected(), 1);
  EXPECT_EQ(rig.mission->ballsStored(), 1) << "the map's count leads the laser's";
  const std::uint64_t taken = rig.t;
  while (rig.t - taken < Mission::kCountSettleUs + rig.c.storage.full_debounce_us + 100000) rig.step();
  ASSERT_EQ(rig.mission->state(), msg::State::Collect) << "still on the way to the second ball";
  EXPECT_EQ(rig.in_track, 0);
  EXPECT_EQ(rig.mission->ballsStored(), 0) << "the settled laser overrules a ball that never came in";
  ASSERT_TRUE(rig.runUntil(msg::State::Return, 60.0));
  EXPECT_EQ(rig.mission->ballsStored(), 1);
}

TEST(Mission, ABallRollingPastTheStartLaserDoesNotEndTheTrip) {
  Rig rig(noExploring());
  rig.addBalls({{0.0f, 4.0f}});
  ASSERT_TRUE(rig.runUntil(msg::State::Collect, 12.0));
  for (int k = 0; k < 300; ++k) {
    rig.start_laser_override = k % 100 < 40;  // 200 ms short every 500 ms
    rig.start_override = 0.005f;
    rig.step();
    ASSERT_EQ(rig.mission->state(), msg::State::Collect) << "at step " << k;
  }
}

TEST(Mission, ADeadEndLaserEndsTheServeByTheStoredCount) {
  Rig rig(noExploring());
  rig.addBalls({{0.5f, 1.5f}, {-0.5f, 1.5f}});
  ASSERT_TRUE(rig.runUntil(msg::State::Serve, 60.0));
  rig.end_laser_dead = true;
  const std::uint64_t began = rig.t;
  ASSERT_TRUE(rig.runUntil(msg::State::Scan, 10.0));
  EXPECT_TRUE(rig.mission->flags() & kFlagServeByCount);
  EXPECT_EQ(rig.in_track, 0);
  EXPECT_LT(rig.t - began, 5000000u);  // 0.6 s spin-up + 1 s + 0.7 s per ball, not the 20 s timeout
}

TEST(Mission, StopParksTheRobotAndStartResumes) {
  Rig rig(noExploring());
  rig.addBalls({{0.0f, 3.0f}});
  ASSERT_TRUE(rig.runUntil(msg::State::Collect, 12.0));
  rig.command = msg::Command::Stop;
  rig.step();
  EXPECT_EQ(rig.mission->state(), msg::State::Idle);
  for (int k = 0; k < 100; ++k) {
    rig.step();
    EXPECT_EQ(rig.out.motion.v, 0.0f);
    EXPECT_FALSE(rig.out.brush);
  }
  rig.command = msg::Command::Start;
  rig.step();
  EXPECT_EQ(rig.mission->state(), msg::State::Scan);
}

TEST(Mission, StandsByWhenNoBallIsFound) {
  Rig rig(noExploring());
  ASSERT_TRUE(rig.runUntil(msg::State::Standby, 15.0));
  const Point parked = rig.pos;
  for (int k = 0; k < 200; ++k) rig.step();
  EXPECT_EQ(rig.pos.x, parked.x);
  EXPECT_EQ(rig.pos.y, parked.y);
}

TEST(Mission, ExploresTheRingBeforeStandingBy) {
  RobotConfig c;
  c.mission.explore_points = 2;
  Rig rig(c);
  ASSERT_TRUE(rig.runUntil(msg::State::Collect, 15.0));
  EXPECT_TRUE(rig.mission->flags() & kFlagExploring);
  ASSERT_TRUE(rig.runUntil(msg::State::Scan, 30.0));
  EXPECT_NEAR(std::hypot(rig.pos.x, rig.pos.y), c.mission.explore_radius, 0.35f);
  ASSERT_TRUE(rig.runUntil(msg::State::Standby, 120.0));
}

}  // namespace
}  // namespace fw
