#include "plant/arena.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <box2d/b2_body.h>
#include <box2d/b2_circle_shape.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>
#include <box2d/b2_world.h>

#include "common/error.hpp"
#include "plant/fixture_tag.hpp"
#include "plant/length_scale.hpp"

namespace hil::plant {

void ObstacleDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(std::isfinite(position.x()) && std::isfinite(position.y()), "position", "must be finite");
  if (shape == Shape::Circle) {
    v.check(radius > 0.0 && radius < 5.0, "radius", "must be in (0, 5) m", radius);
  } else {
    v.check(half_extents.x() > 0.0 && half_extents.y() > 0.0 && half_extents.x() <= 500.0 && half_extents.y() <= 500.0,
            "half_extents", "must be in (0, 500] m");
    v.check(std::isfinite(angle), "angle", "must be finite");
  }
}

void ArenaDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(size_x >= 1.0 && size_x <= 1000.0, "size_x", "must be in [1, 1000] m", size_x);
  v.check(size_y >= 1.0 && size_y <= 1000.0, "size_y", "must be in [1, 1000] m", size_y);
  v.check(wall_restitution >= 0.0 && wall_restitution <= 1.0, "wall_restitution", "must be in [0, 1]",
          wall_restitution);
  v.check(wall_friction >= 0.0, "wall_friction", "must be >= 0", wall_friction);
  v.check(bin_radius > 0.0 && bin_radius < 0.5 * std::min(size_x, size_y), "bin_radius",
          "must be > 0 and inside the arena", bin_radius);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto where = v.path("obstacles") + "[" + std::to_string(i) + "]";
    obstacles[i].validate(where);
    if (!contains(obstacles[i].position, 0.0))
      throw ConfigError(where + ".position", "outside the arena");
  }
}

double ObstacleDef::clearance(const Eigen::Vector2d& p) const {
  if (shape == Shape::Circle) return std::max(0.0, (p - position).norm() - radius);
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-angle) * (p - position);  // in the box's frame
  const Eigen::Vector2d outside = (local.cwiseAbs() - half_extents).cwiseMax(0.0);
  return outside.norm();
}

bool ArenaDef::contains(const Eigen::Vector2d& p, double margin) const {
  return std::abs(p.x()) <= 0.5 * size_x - margin && std::abs(p.y()) <= 0.5 * size_y - margin;
}

static void addStatic(b2World& world, const b2Shape& shape, const b2Vec2& at, float angle,
                      FixtureTag tag, float restitution, float friction, float threshold) {
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.position = at;
  bd.angle = angle;
  b2Body* body = world.CreateBody(&bd);
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.restitution = restitution;
  fd.friction = friction;
  fd.restitutionThreshold = threshold;
  fd.userData.pointer = tag.pack();
  body->CreateFixture(&fd);
}

void buildArena(b2World& world, const ArenaDef& def, float restitution_threshold) {
  const double t = 0.25;  // m, wall thickness
  const double hx = 0.5 * def.size_x, hy = 0.5 * def.size_y;
  struct Wall { WallSide side; double cx, cy, half_x, half_y; };
  const Wall walls[] = {
      {WallSide::West, -hx - t, 0.0, t, hy + 2 * t},
      {WallSide::East, hx + t, 0.0, t, hy + 2 * t},
      {WallSide::South, 0.0, -hy - t, hx + 2 * t, t},
      {WallSide::North, 0.0, hy + t, hx + 2 * t, t},
  };
  const auto rest = static_cast<float>(def.wall_restitution);
  const auto fric = static_cast<float>(def.wall_friction);
  for (const Wall& w : walls) {
    b2PolygonShape box;
    box.SetAsBox(toB2(w.half_x), toB2(w.half_y));
    addStatic(world, box, toB2(Eigen::Vector2d{w.cx, w.cy}), 0.0f,
              {FixtureKind::Wall, static_cast<std::uint32_t>(w.side)}, rest, fric,
              restitution_threshold);
  }
  for (std::size_t i = 0; i < def.obstacles.size(); ++i) {
    const ObstacleDef& o = def.obstacles[i];
    const FixtureTag tag{FixtureKind::Obstacle, static_cast<std::uint32_t>(i)};
    if (o.shape == ObstacleDef::Shape::Circle) {
      b2CircleShape circle;
      circle.m_radius = toB2(o.radius);
      addStatic(world, circle, toB2(o.position), 0.0f, tag, rest, fric, restitution_threshold);
    } else {
      b2PolygonShape box;
      box.SetAsBox(toB2(o.half_extents.x()), toB2(o.half_extents.y()));
      addStatic(world, box, toB2(o.position), static_cast<float>(o.angle), tag, rest, fric,
                restitution_threshold);
    }
  }
}

}  // namespace hil::plant
