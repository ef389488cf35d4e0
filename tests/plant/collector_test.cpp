#include <gtest/gtest.h>

#include "plant_test_support.hpp"

namespace hil::plant {
namespace {

using namespace time_literals;
using testing::drive;
using testing::emptyArena;
using testing::wheelsFor;

// The robot starts at the origin facing +y; its front face is at y = 0.2 m.
PlantDef ballsAhead(std::initializer_list<double> ys) {
  PlantDef def = emptyArena();
  for (double y : ys) def.balls.push_back({{0.0, y}, {0.0, 0.0}});
  return def;
}

TEST(Collector, CapturesBallTouchingTheBrush) {
  Plant plant(ballsAhead({0.35}), 1);
  plant.commandMechanisms({.brush = true, .turntable = true});
  SimTime captured_at = SimTime::max();
  drive(plant, wheelsFor(plant.def().chassis, 0.2, 0.0), 1_s, [&](const Plant& p) {
    for (const PlantEvent& e : p.events())
      if (e.kind == EventKind::BallCaptured) {
        EXPECT_EQ(e.ball, 0u);
        EXPECT_NEAR(e.where.y(), 0.35, 0.02);
        captured_at = e.time;
        // The brush reached the ball before the chassis face did.
        EXPECT_LT(p.truth().chassis.pose.position.y() + 0.2, 0.35 - 0.02);
      }
  });
  ASSERT_NE(captured_at, SimTime::max());
  const Truth& t = plant.truth();
  EXPECT_TRUE(t.floor.empty());
  EXPECT_EQ(t.captured, 1);
}

TEST(Collector, CapturedBallReachesTheTrackAfterItsTransit) {
  Plant plant(ballsAhead({0.35}), 1);
  plant.commandMechanisms({.brush = true, .turntable = true});
  SimTime captured = SimTime::max(), stored = SimTime::max();
  drive(plant, {0.0, 0.0}, 10_ms);
  drive(plant, wheelsFor(plant.def().chassis, 0.2, 0.0), 4_s, [&](const Plant& p) {
    for (const PlantEvent& e : p.events()) {
      if (e.kind == EventKind::BallCaptured) captured = e.time;
      if (e.kind == EventKind::BallStored) stored = e.time;
    }
  });
  ASSERT_NE(stored, SimTime::max());
  const auto& d = plant.def();
  const SimTime notch = SimTime::seconds(60.0 / (d.storage.turntable_rpm * d.storage.turntable_notches));
  EXPECT_GE(stored - captured, d.collector.transit_time);
  EXPECT_LE(stored - captured, d.collector.transit_time + notch);
  EXPECT_EQ(plant.truth().storage.in_track, 1);
  EXPECT_NEAR(plant.truth().storage.end_distance, 0.0, 1e-9);  // waits at the serve entrance
}

TEST(Collector, BrushOffPushesTheBallInstead) {
  Plant plant(ballsAhead({0.35}), 1);
  drive(plant, wheelsFor(plant.def().chassis, 0.2, 0.0), 2_s);
  const Truth& t = plant.truth();
  ASSERT_EQ(t.floor.size(), 1u);
  EXPECT_EQ(t.captured, 0);
  EXPECT_GT(t.floor[0].position.y(), 0.5);  // shoved ahead of the robot
}

TEST(Collector, FullStorageBlocksTheBrushAndReportsTheRefusedBallOncePerTouch) {
  PlantDef def = ballsAhead({0.35, 0.6, 0.85});
  def.storage.track_capacity = 1;
  def.storage.turntable_notches = 1;
  def.storage.turntable_rpm = 60.0;
  Plant plant(def, 1);
  plant.commandMechanisms({.brush = true, .turntable = true});
  std::vector<BallId> refused;
  drive(plant, wheelsFor(def.chassis, 0.1, 0.0), 9_s, [&](const Plant& p) {
    for (const PlantEvent& e : p.events())
      if (e.kind == EventKind::BallRefused) {
        refused.push_back(e.ball);
        EXPECT_TRUE(p.truth().storage.collector_blocked);
      }
  });
  EXPECT_EQ(refused, std::vector<BallId>{2u});  // the brush keeps pushing it: one touch, one event
  const Truth& t = plant.truth();
  EXPECT_EQ(t.captured, 2);
  EXPECT_EQ(t.storage.in_track, 1);
  EXPECT_EQ(t.storage.in_turntable, 1);
  EXPECT_TRUE(t.storage.collector_blocked);
  ASSERT_EQ(t.floor.size(), 1u);
  EXPECT_EQ(t.floor[0].id, 2u);
}

}  // namespace
}  // namespace hil::plant
