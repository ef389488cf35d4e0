#include "plant/storage.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace hil::plant {
namespace {

using namespace time_literals;

constexpr double kR = 0.02;  // ball radius, m

struct Rig {
  StorageDef def;
  Storage storage;
  std::vector<PlantEvent> events;
  SimTime now;

  explicit Rig(StorageDef d = {}) : def(d), storage(d, kR) {}
  void run(SimTime duration, bool turntable = true) {
    const SimTime end = now + duration;
    while (now < end) {
      now += 1_ms;
      storage.step(now, 1_ms, turntable, events);
    }
  }
};

TEST(Storage, TrackLengthHoldsItsCapacityPlusTheStartGap) {
  Rig rig;
  EXPECT_NEAR(rig.storage.trackLength(), 8 * 2 * kR + rig.def.start_gap, 1e-12);
  EXPECT_DOUBLE_EQ(rig.storage.startDistance(), rig.storage.trackLength());
  EXPECT_DOUBLE_EQ(rig.storage.endDistance(), rig.storage.trackLength());
}

TEST(Storage, EndLaserSeesABallOnceItHasRolledToTheEntrance) {
  Rig rig;
  rig.storage.receive(7);
  rig.run(600_ms);  // a notch passes at 0.5 s
  ASSERT_EQ(rig.storage.inTrack(), 1);
  EXPECT_GT(rig.storage.endDistance(), 0.1);
  EXPECT_FALSE(rig.storage.ballAtEntrance());
  const double roll = (rig.storage.trackLength() - 2 * kR) / rig.def.roll_speed;  // s
  rig.run(SimTime::seconds(roll));
  EXPECT_TRUE(rig.storage.ballAtEntrance());
  EXPECT_NEAR(rig.storage.endDistance(), 0.0, 1e-12);
  EXPECT_EQ(rig.storage.takeFromEntrance(), 7u);
  EXPECT_DOUBLE_EQ(rig.storage.endDistance(), rig.storage.trackLength());
}

TEST(Storage, TurntableDropsOneBallPerNotch) {
  Rig rig;
  for (BallId id = 0; id < 3; ++id) rig.storage.receive(id);
  rig.run(2_s);
  ASSERT_EQ(rig.events.size(), 3u);
  const SimTime notch = SimTime::seconds(60.0 / (rig.def.turntable_rpm * rig.def.turntable_notches));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(rig.events[i].kind, EventKind::BallStored);
    EXPECT_EQ(rig.events[i].ball, i);
    EXPECT_EQ(rig.events[i].time, notch * static_cast<std::int64_t>(i + 1));
  }
}

TEST(Storage, StoppedTurntableHoldsItsBalls) {
  Rig rig;
  rig.storage.receive(0);
  rig.run(3_s, /*turntable=*/false);
  EXPECT_EQ(rig.storage.inTrack(), 0);
  EXPECT_EQ(rig.storage.inTurntable(), 1);
}

TEST(Storage, StartLaserReadsFullAtCapacity) {
  Rig rig;
  std::vector<double> start_at_count(9, -1.0);
  for (BallId id = 0; id < 10; ++id) {
    rig.storage.receive(id);
    rig.run(2_s);
    start_at_count[static_cast<std::size_t>(rig.storage.inTrack())] = rig.storage.startDistance();
  }
  EXPECT_EQ(rig.storage.inTrack(), 8);
  EXPECT_EQ(rig.storage.inTurntable(), 2);  // the track is full: the rest wait in the notches
  EXPECT_NEAR(start_at_count[8], rig.def.start_gap, 1e-9);
  EXPECT_NEAR(start_at_count[7], rig.def.start_gap + 2 * kR, 1e-9);
  EXPECT_NEAR(start_at_count[1], rig.storage.trackLength() - 2 * kR, 1e-9);
  // Balls rest touching, front first, front at the entrance.
  const auto s = rig.storage.positions();
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_NEAR(s[i - 1] - s[i], 2 * kR, 1e-9);
  EXPECT_NEAR(s.front(), rig.storage.trackLength() - kR, 1e-9);
}

TEST(Storage, FillsCompletelyWithoutAStartGap) {
  for (double r : {0.019, 0.02, 0.0201}) {
    StorageDef def;
    def.start_gap = 0.0;
    Storage storage(def, r);
    std::vector<PlantEvent> events;
    for (BallId id = 0; id < 8; ++id) storage.receive(id);
    SimTime now;
    for (int i = 0; i < 8000; ++i) storage.step(now += 1_ms, 1_ms, true, events);
    EXPECT_EQ(storage.inTrack(), 8) << "r=" << r;
    EXPECT_NEAR(storage.startDistance(), 0.0, 1e-9) << "r=" << r;
  }
}

TEST(Storage, RoomCountsBallsStillOnTheRamp) {
  Rig rig;
  EXPECT_TRUE(rig.storage.hasRoom(3));
  EXPECT_FALSE(rig.storage.hasRoom(4));
  rig.storage.receive(0);
  EXPECT_FALSE(rig.storage.hasRoom(3));
}

TEST(Storage, RejectsImpossibleDefinitions) {
  StorageDef def;
  def.track_capacity = 0;
  EXPECT_THROW(def.validate(), ConfigError);
  def = {};
  def.turntable_rpm = -1;
  try {
    def.validate("plant.storage");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "plant.storage.turntable_rpm");
  }
}

}  // namespace
}  // namespace hil::plant
