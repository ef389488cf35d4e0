#include "plant/serve.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "plant/storage.hpp"
#include "plant_test_support.hpp"

namespace hil::plant {
namespace {

using namespace time_literals;
using testing::drive;
using testing::emptyArena;
using testing::wheelsFor;

struct Rig {
  ServeDef def;
  Storage storage{StorageDef{}, 0.02};
  ServeMechanism serve{def};
  std::vector<PlantEvent> events;
  std::vector<LaunchRequest> launches;
  SimTime now;

  explicit Rig(int balls) {
    for (BallId id = 0; id < static_cast<BallId>(balls); ++id) storage.receive(id);
    run(6_s, false, false);  // turntable fills the track
    events.clear();
  }
  void run(SimTime duration, bool feed, bool wheel) {
    const SimTime end = now + duration;
    while (now < end) {
      now += 1_ms;
      storage.step(now, 1_ms, true, events);
      serve.step(now, 1_ms, feed, wheel, storage, events, launches);
    }
  }
};

TEST(ServeMechanism, FeedsOneBallPerRodRevolutionUntilTheTrackIsEmpty) {
  Rig rig(8);
  ASSERT_EQ(rig.storage.inTrack(), 8);
  const SimTime start = rig.now;
  rig.run(6_s, true, true);
  ASSERT_EQ(rig.events.size(), 8u);
  const SimTime period = SimTime::seconds(1.0 / rig.def.rate);
  for (std::size_t i = 0; i < rig.events.size(); ++i) {
    EXPECT_EQ(rig.events[i].kind, EventKind::BallFed);
    EXPECT_EQ(rig.events[i].time - start, period * static_cast<std::int64_t>(i + 1));
  }
  EXPECT_EQ(rig.launches.size(), 8u);
  EXPECT_EQ(rig.storage.inTrack(), 0);
  EXPECT_DOUBLE_EQ(rig.storage.endDistance(), rig.storage.trackLength());
}

TEST(ServeMechanism, NothingLeavesUnlessRodAndWheelBothRun) {
  Rig rig(3);
  rig.run(3_s, true, false);
  rig.run(3_s, false, true);
  EXPECT_TRUE(rig.events.empty());
  EXPECT_EQ(rig.storage.inTrack(), 3);
}

TEST(ServeMechanism, SpinningUpWheelLaunchesSlowerThanASpunUpOne) {
  Rig rig(2);
  rig.run(1_s, true, true);
  ASSERT_EQ(rig.launches.size(), 1u);
  rig.run(1_s, true, true);
  ASSERT_EQ(rig.launches.size(), 2u);
  // Fed after one rod period, at the wheel one channel time later; the wheel spins up as
  // 1 - exp(-t / spinup).
  const double period = 1.0 / rig.def.rate, channel = rig.def.channel_time.toSeconds();
  for (int i = 0; i < 2; ++i) {
    const double t = (i + 1) * period + channel;
    const double expected = rig.def.launch_speed * (1.0 - std::exp(-t / rig.def.wheel_spinup));
    EXPECT_NEAR(rig.launches[static_cast<std::size_t>(i)].speed, expected, 1e-9);
  }
  EXPECT_LT(rig.launches[0].speed, rig.launches[1].speed);
}

// Captures the balls placed ahead of a robot at `at` facing +y, then serves them.
std::unique_ptr<Plant> collectThenServe(Eigen::Vector2d at, int balls) {
  PlantDef def = emptyArena();
  def.start = {at, 0.5 * kPi};
  for (int i = 0; i < balls; ++i) def.balls.push_back({at + Eigen::Vector2d{0.0, 0.35 + 0.1 * i}, {0.0, 0.0}});
  auto plant = std::make_unique<Plant>(def, 1);
  plant->commandMechanisms({.brush = true, .turntable = true});
  drive(*plant, wheelsFor(def.chassis, 0.2, 0.0), 2_s);
  drive(*plant, {0.0, 0.0}, 3_s);
  plant->commandMechanisms({.turntable = true, .feed = true, .serve_wheel = true});
  return plant;
}

TEST(Serve, BallsServedAtTheClearingPointLandInTheBin) {
  auto owned = collectThenServe({0.0, 0.0}, 3);
  Plant& plant = *owned;
  ASSERT_EQ(plant.truth().storage.in_track, 3);
  int launched = 0, cleared = 0;
  drive(plant, {0.0, 0.0}, 4_s, [&](const Plant& p) {
    launched += testing::countEvents(p, EventKind::BallLaunched);
    cleared += testing::countEvents(p, EventKind::BallCleared);
    if (!p.truth().flying.empty()) {
      EXPECT_TRUE(p.truth().floor.empty());
    }
  });
  EXPECT_EQ(launched, 3);
  EXPECT_EQ(cleared, 3);
  EXPECT_EQ(plant.truth().cleared, 3);
  EXPECT_TRUE(plant.truth().floor.empty());
}

TEST(Serve, BallsServedAwayFromTheBinLandOnTheFloorAgain) {
  const Eigen::Vector2d at{3.0, 3.0};
  auto owned = collectThenServe(at, 2);
  Plant& plant = *owned;
  const double robot_y = plant.truth().chassis.pose.position.y();
  std::vector<PlantEvent> landed;
  drive(plant, {0.0, 0.0}, 4_s, [&](const Plant& p) {
    for (const PlantEvent& e : p.events())
      if (e.kind == EventKind::BallLanded) landed.push_back(e);
  });
  ASSERT_EQ(landed.size(), 2u);
  EXPECT_EQ(plant.truth().cleared, 0);
  ASSERT_EQ(plant.truth().floor.size(), 2u);
  EXPECT_EQ(plant.truth().floor[0].id, landed[0].ball);
  // Lobbed backwards (−y) from the rear exit: behind the robot, within about a metre.
  const double exit_y = robot_y + plant.def().serve.exit_offset.x();
  for (const PlantEvent& e : landed) {
    EXPECT_NEAR(e.where.x(), at.x(), 0.05);
    EXPECT_LT(e.where.y(), exit_y - 0.1);
    EXPECT_GT(e.where.y(), exit_y - 1.0);
  }
}

}  // namespace
}  // namespace hil::plant
