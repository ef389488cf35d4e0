#pragma once
// Everything that defines a plant, with defaults for the paper's robot in a 10 m × 10 m field.

#include <string>
#include <vector>

#include "common/pose.hpp"
#include "common/sim_time.hpp"
#include "common/units.hpp"
#include "plant/arena.hpp"
#include "plant/ball.hpp"
#include "plant/chassis.hpp"
#include "plant/collector.hpp"
#include "plant/serve.hpp"
#include "plant/storage.hpp"

namespace hil::plant {

inline constexpr SimTime kDefaultStep = SimTime::ms(1);

struct PlantDef {
  ArenaDef arena;
  BallDef ball;
  std::vector<BallSpawn> balls;  // placed as listed
  ScatterDef scatter;            // plus this many scattered (seeded)
  ChassisDef chassis;
  Pose2 start{{0.0, 0.0}, 0.5 * kPi};  // the paper starts at the clearing point facing +y
  CollectorDef collector;
  StorageDef storage;
  ServeDef serve;
  SimTime contact_release = SimTime::ms(50);  // a touch broken for less than this is the same collision
  int velocity_iterations = 8;  // Box2D solver iterations
  int position_iterations = 3;

  // The keys of `plant` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.section("arena", arena, "the walled field");
    a.points("balls", balls, &BallSpawn::position, "m", "balls placed as listed, [[x, y], …]");
    a.section("scatter", scatter, "balls scattered at random, besides those listed");
    a.section("start", "the robot's start pose", [&](auto& s) {
      s.field("position", start.position, "m", "[x, y]");
      s.degrees("heading_deg", start.heading, "counter-clockwise from east (90: facing north)");
    });
    a.section("chassis", chassis, "the differential-drive chassis");
    a.section("motor", chassis.motor, "the two wheel motors and their driver");
    a.section("collector", collector, "the brush that collects balls");
    a.section("storage", storage, "turntable and track");
    a.section("serve", serve, "the serve mechanism");
    a.section("ball", ball, "the balls");
  }

  // Throws ConfigError naming the first impossible value.
  void validate(const std::string& at = "plant") const;
};

}  // namespace hil::plant
