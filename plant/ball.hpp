#pragma once
// Table-tennis balls on the floor: their physical definition, where they start, and the
// seeded scatter that places them.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/pose.hpp"
#include "common/random.hpp"

class b2Body;
class b2World;

namespace hil::plant {

struct ArenaDef;

// A ball keeps its id for life: on the floor, in the storage, in flight, on the floor again.
using BallId = std::uint32_t;
inline constexpr BallId kNoBall = std::numeric_limits<BallId>::max();

struct BallDef {
  double radius = 0.020;               // m, ITTF regulation 40 mm ball
  double mass = 0.0027;                // kg, ITTF regulation 2.7 g
  double restitution = 0.8;            // celluloid/ABS ball on hard surfaces, 0.75–0.9
  double friction = 0.05;              // contact friction; balls do not spin in the 2-D plant
  double rolling_decel = 0.1;          // m/s², rolling resistance on a hard floor (≈ 0.01 g)
  double linear_damping = 0.2;         // 1/s, air drag at rolling speeds
  double restitution_threshold = 0.05; // m/s, slower impacts stick (Box2D's default, 1 m/s, kills slow bounces)

  // The keys of `plant.ball` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("radius", radius, "m", "40 mm regulation ball");
    a.field("mass", mass, "kg", "2.7 g regulation ball");
    a.field("restitution", restitution, "", "bounce on hard surfaces");
    a.field("rolling_decel", rolling_decel, "m/s²", "rolling resistance");
  }

  void validate(const std::string& at = "ball") const;
};

struct BallSpawn {
  Eigen::Vector2d position{0.0, 0.0};  // m
  Eigen::Vector2d velocity{0.0, 0.0};  // m/s
};

// Seeded random scatter over the arena, keeping clear of walls, obstacles, other balls, the
// robot's start pose and the clearing bin.
// Balls in one run, listed and scattered together: beyond this a run takes minutes and gigabytes.
inline constexpr int kMaxBalls = 1000;

struct ScatterDef {
  int count = 0;                // balls to scatter
  double wall_margin = 0.3;     // m, from the walls
  double min_separation = 0.2;  // m, between ball centres, and from obstacle surfaces
  double keep_out = 1.0;        // m, radius kept free around the start pose and the origin
  int max_attempts = 100000;    // rejection-sampling budget before giving up

  // The keys of `plant.scatter` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("count", count, "balls", "scattered at random (seeded)");
    a.field("wall_margin", wall_margin, "m", "from the walls");
    a.field("min_separation", min_separation, "m", "between balls, and from obstacle surfaces");
    a.field("keep_out", keep_out, "m", "radius kept free around the start and the origin");
  }

  void validate(const std::string& at = "scatter") const;
};

// Positions for `def.count` balls, appended after `existing` ones (which they also keep clear
// of). Throws ConfigError when the arena cannot hold them.
std::vector<Eigen::Vector2d> scatterBalls(const ScatterDef& def, const ArenaDef& arena,
                                          const Pose2& start, const std::vector<BallSpawn>& existing,
                                          Rng& rng);

b2Body* createBallBody(b2World& world, const BallDef& def, BallId id, const BallSpawn& spawn);

}  // namespace hil::plant
