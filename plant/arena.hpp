#pragma once
// The arena: a walled rectangle centred on the clearing point, with static obstacles (table
// legs) and the clearing bin, a landing region around the origin for served balls.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

class b2World;

namespace hil::plant {

struct ObstacleDef {
  enum class Shape { Circle, Box };
  Shape shape = Shape::Circle;
  Eigen::Vector2d position{0.0, 0.0};          // m, centre in the world frame
  double radius = 0.025;                       // m, circle (a 50 mm table leg)
  Eigen::Vector2d half_extents{0.025, 0.025};  // m, box
  double angle = 0.0;                          // rad, box orientation

  // The keys of each `plant.arena.obstacles` entry (common/config_archive.hpp): the key that
  // gives the centre, circle or box, gives the shape.
  template <class A>
  void describe(A& a) {
    const bool circle = a.field("circle", position, "m", "a circle's centre [x, y]");
    if (a.field("box", position, "m", "a box's centre [x, y]")) shape = Shape::Box;
    a.check(circle != (shape == Shape::Box), "circle", "an obstacle is either 'circle: [x, y]' or 'box: [x, y]'");
    a.field("radius", radius, "m", "circle");
    a.field("half_extents", half_extents, "m", "box, [x, y]");
    a.degrees("angle_deg", angle, "box orientation");
  }

  void validate(const std::string& at) const;
  // m from the obstacle's surface to `p`; 0 inside it.
  double clearance(const Eigen::Vector2d& p) const;
};

struct ArenaDef {
  double size_x = 10.0;          // m, inner width along x (the paper's field is about 10 m)
  double size_y = 10.0;          // m, inner depth along y
  // Walls and obstacles against the chassis bumper; balls bounce with their own, larger,
  // restitution (Box2D takes the larger of the two).
  double wall_restitution = 0.1;
  double wall_friction = 0.4;
  double bin_radius = 0.75;      // m, clearing bin: a served ball landing this close to the origin is cleared
  std::vector<ObstacleDef> obstacles;

  // The keys of `plant.arena` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.pair("size", size_x, size_y, "m", "inner width (x) and depth (y), centred on the clearing point");
    a.field("bin_radius", bin_radius, "m", "a served ball landing this close to the origin is cleared");
    a.field("wall_restitution", wall_restitution, "", "walls and obstacles against the chassis (balls bounce with their own)");
    a.field("wall_friction", wall_friction, "", "walls and obstacles against the chassis");
    a.list("obstacles", obstacles, "static obstacles (table legs), each a circle or a box");
  }

  void validate(const std::string& at = "arena") const;
  bool contains(const Eigen::Vector2d& p, double margin) const;
};

// Which wall: the arena's side at -x, +x, -y, +y.
enum class WallSide : std::uint32_t { West = 0, East = 1, South = 2, North = 3 };

// Adds walls (as thick boxes outside the rectangle, robust against tunnelling) and obstacles as
// static bodies, tagged for contact reporting.
void buildArena(b2World& world, const ArenaDef& def, float restitution_threshold);

}  // namespace hil::plant
