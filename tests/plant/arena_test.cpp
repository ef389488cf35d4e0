#include "plant/arena.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "plant_test_support.hpp"

namespace hil::plant {
namespace {

using namespace time_literals;

TEST(Arena, WallsKeepTheRobotInside) {
  PlantDef def = testing::emptyArena();
  def.start = {{4.0, 0.0}, 0.0};
  Plant plant(def, 1);
  testing::drive(plant, testing::wheelsFor(def.chassis, 0.8, 0.0), 4_s);
  EXPECT_LT(plant.truth().chassis.pose.position.x(), 0.5 * def.arena.size_x);
  ASSERT_EQ(plant.truth().chassis_contacts.size(), 1u);
  EXPECT_EQ(plant.truth().chassis_contacts[0].index, static_cast<std::uint32_t>(WallSide::East));
}

TEST(Arena, ContainsChecksTheMargin) {
  ArenaDef a;
  EXPECT_TRUE(a.contains({4.9, -4.9}, 0.0));
  EXPECT_FALSE(a.contains({4.9, 0.0}, 0.2));
  EXPECT_FALSE(a.contains({0.0, -5.1}, 0.0));
}

TEST(Arena, RejectsObstaclesOutsideIt) {
  ArenaDef a;
  a.obstacles.push_back({.position = {7.0, 0.0}});
  try {
    a.validate("plant.arena");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "plant.arena.obstacles[0].position");
  }
}

}  // namespace
}  // namespace hil::plant
