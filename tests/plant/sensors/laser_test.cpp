#include "plant/sensors/laser.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "plant_test_support.hpp"

namespace hil::sensors {
namespace {

using namespace time_literals;

TEST(Laser, ReadsTheTrackWithItsNoise) {
  LaserDef def;
  def.dropout_prob = 0.0;
  Laser laser(def, TrackLaser::Start);
  plant::Truth t;
  t.storage.start_distance = 0.05;
  Rng rng(3);
  double s = 0, s2 = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const double r = laser.sample(t, SimTime::ms(20) * i, rng).range;
    s += r;
    s2 += r * r;
  }
  const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.05, 1e-4);
  EXPECT_NEAR(sd, def.noise + def.noise_per_m * 0.05, 1e-4);
}

TEST(Laser, ReportsOutOfRangeBeyondItsReachAndOnLostReturns) {
  LaserDef def;
  def.max_range = 0.2;
  def.dropout_prob = 0.1;
  Laser laser(def, TrackLaser::End);
  plant::Truth t;
  t.storage.end_distance = 0.33;
  Rng rng(4);
  EXPECT_EQ(laser.sample(t, SimTime::zero(), rng).status, RangeStatus::OutOfRange);
  t.storage.end_distance = 0.01;
  int lost = 0;
  for (int i = 0; i < 10000; ++i) lost += laser.sample(t, SimTime::zero(), rng).status == RangeStatus::OutOfRange;
  EXPECT_NEAR(lost / 10000.0, 0.1, 0.01);
}

TEST(Laser, FollowsTheStorageAsBallsComeAndGo) {
  plant::PlantDef def = plant::testing::emptyArena();
  def.balls.push_back({{0.0, 0.35}, {0.0, 0.0}});
  plant::Plant plant(def, 1);
  LaserDef ldef;
  ldef.dropout_prob = 0.0;
  Laser end(ldef, TrackLaser::End);
  Rng rng(5);
  const double empty = end.sample(plant.truth(), plant.now(), rng).range;
  plant.commandMechanisms({.brush = true, .turntable = true});
  plant::testing::drive(plant, plant::testing::wheelsFor(def.chassis, 0.2, 0.0), 1_s);
  plant::testing::drive(plant, {0.0, 0.0}, 3_s);
  const double waiting = end.sample(plant.truth(), plant.now(), rng).range;
  EXPECT_NEAR(empty, plant.truth().storage.track_length, 0.01);
  EXPECT_NEAR(waiting, 0.0, 0.01);
}

}  // namespace
}  // namespace hil::sensors
