// The typed views of the bench's groups (generated from robot.dbc into bench_groups_views.hpp):
// values by name, in the group's order, converting what a member cannot hold safely.
#include "firmware_iface/bench_groups_views.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "firmware_iface/catalogue.hpp"

namespace hil::fwif {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(BenchViews, ReadAGroupsValuesByNameInTheGroupsOrder) {
  const views::WheelCmd w = views::WheelCmd::from({95.5, -20.25, 7});
  EXPECT_EQ(w.left_rpm, 95.5);
  EXPECT_EQ(w.right_rpm, -20.25);
  EXPECT_EQ(w.counter, 7.0);
  static_assert(views::WheelCmd::kGroup == Group::WheelCmd);
  static_assert(views::PoseEst::kGroup == Group::PoseEst);
  EXPECT_EQ(info(views::CameraDetection::kGroup).name, "detection");
}

TEST(BenchViews, WriteBackTheSameValuesWithNanInTheSlotsTheGroupLacks) {
  views::PoseEst p;
  p.x = 1.5;
  p.y = -2.0;
  p.heading = 0.25;
  p.speed = 0.5;
  const GroupValues v = p.values();
  EXPECT_EQ(v[0], 1.5);
  EXPECT_EQ(v[1], -2.0);
  EXPECT_EQ(v[2], 0.25);
  EXPECT_EQ(v[3], 0.5);
  for (std::size_t i = info(Group::PoseEst).signals.size(); i < kMaxGroupSignals; ++i) EXPECT_TRUE(std::isnan(v[i])) << i;
}

TEST(BenchViews, OneBitSignalsAreBoolsAndValueTablesEnums) {
  const views::MechCmd m = views::MechCmd::from({1, 0, 1, 0, 3});
  EXPECT_TRUE(m.brush);
  EXPECT_FALSE(m.turntable);
  EXPECT_TRUE(m.feed);
  EXPECT_EQ(m.values()[0], 1.0);
  const views::FwState s = views::FwState::from({7, 1, 2, 3, 4, 5});
  EXPECT_EQ(s.state, views::FwState::State::Standby);
  EXPECT_EQ(s.values()[0], 7.0);
  EXPECT_EQ(views::BenchControl::from({2, 1}).command, views::BenchControl::Command::Stop);
  EXPECT_EQ(views::LaserStart::from({0.5, 1, 9}).status, views::LaserStart::Status::OutOfRange);
}

TEST(BenchViews, ConvertNanAndOutOfRangeValuesToTheNearestTheyCanHold) {
  EXPECT_FALSE(views::MechCmd::from({kNan}).brush);
  EXPECT_EQ(views::FwState::from({kNan}).state, views::FwState::State::Boot);  // the zero value
  EXPECT_EQ(static_cast<int>(views::FwState::from({300.0}).state), 255);
  EXPECT_EQ(static_cast<int>(views::FwState::from({-5.0}).state), 0);
  EXPECT_EQ(static_cast<int>(views::FwState::from({std::numeric_limits<double>::infinity()}).state), 255);
  EXPECT_EQ(static_cast<int>(views::FwState::from({6.6}).state), 7);  // rounded
  EXPECT_TRUE(std::isnan(views::WheelCmd::from({kNan}).left_rpm));     // numbers pass as they are
}

TEST(BenchViews, AViewsValuesEncodeAndDecodeThroughTheCatalogue) {
  const Catalogue cat = Catalogue::robot();
  views::GnssStatus g;
  g.quality = views::GnssStatus::Quality::RtkFixed;
  g.satellites = 12;
  g.hdop = 0.9;
  g.height = 41.5;
  g.counter = 3;
  CanFrame f;
  ASSERT_TRUE(cat.encode(views::GnssStatus::kGroup, g.values(), f));
  Group group{};
  GroupValues v{};
  ASSERT_EQ(cat.decode(f, group, v), DecodeStatus::Ok);
  EXPECT_EQ(group, Group::GnssStatus);
  const views::GnssStatus back = views::GnssStatus::from(v);
  EXPECT_EQ(back.quality, views::GnssStatus::Quality::RtkFixed);
  EXPECT_EQ(back.satellites, 12.0);
  EXPECT_NEAR(back.hdop, 0.9, 0.05);
  EXPECT_NEAR(back.height, 41.5, 0.05);
}

}  // namespace
}  // namespace hil::fwif
