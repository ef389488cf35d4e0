#include "plant/plant_def.hpp"

#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "plant/plant.hpp"

namespace hil::plant {
namespace {

using namespace time_literals;

std::string keyOfError(const PlantDef& def) {
  try {
    def.validate();
  } catch (const ConfigError& e) {
    return e.key();
  }
  return "";
}

TEST(PlantDef, DefaultsAreValid) { EXPECT_EQ(keyOfError(PlantDef{}), ""); }

TEST(PlantDef, NamesTheFieldOfAnImpossibleValue) {
  PlantDef d;
  d.chassis.wheel_radius = -0.05;
  EXPECT_EQ(keyOfError(d), "plant.chassis.wheel_radius");
  d = {};
  d.chassis.motor.time_constant = 0.0;
  EXPECT_EQ(keyOfError(d), "plant.chassis.motor.time_constant");
  d = {};
  d.ball.mass = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(keyOfError(d), "plant.ball.mass");
  d = {};
  d.serve.elevation = 2.0;
  EXPECT_EQ(keyOfError(d), "plant.serve.elevation");
  d = {};
  d.balls.push_back({{0.0, 9.0}, {0.0, 0.0}});
  EXPECT_EQ(keyOfError(d), "plant.balls[0].position");
  d = {};
  d.start.position = {20.0, 0.0};
  EXPECT_EQ(keyOfError(d), "plant.start");
}

TEST(PlantDef, ErrorMessageCarriesTheValue) {
  PlantDef d;
  d.storage.track_capacity = -3;
  try {
    d.validate();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "plant.storage.track_capacity: must be in [1, 1000] (got -3)");
  }
}

TEST(Plant, RefusesAnInvalidDefinition) {
  PlantDef d;
  d.arena.size_x = 0.0;
  EXPECT_THROW(Plant(d, 1), ConfigError);
}

TEST(Plant, RefusesToStepFromTheWrongTime) {
  Plant plant(PlantDef{}, 1);
  EXPECT_THROW(plant.step(5_ms, 1_ms), std::invalid_argument);
  EXPECT_THROW(plant.step(0_ms, 0_ms), std::invalid_argument);
  plant.step(0_ms, 1_ms);
  EXPECT_EQ(plant.now(), 1_ms);
}

}  // namespace
}  // namespace hil::plant
