#include "plant/ball.hpp"

#include <cmath>

#include <box2d/b2_body.h>
#include <box2d/b2_circle_shape.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_world.h>

#include "common/error.hpp"
#include "common/units.hpp"
#include "plant/arena.hpp"
#include "plant/fixture_tag.hpp"
#include "plant/length_scale.hpp"

namespace hil::plant {

void BallDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(radius >= 0.005 && radius <= 0.2, "radius", "must be in [0.005, 0.2] m", radius);
  v.check(mass > 0.0 && mass <= 10.0, "mass", "must be in (0, 10] kg", mass);
  v.check(restitution >= 0.0 && restitution <= 1.0, "restitution", "must be in [0, 1]", restitution);
  v.check(friction >= 0.0 && friction <= 10.0, "friction", "must be in [0, 10]", friction);
  v.check(rolling_decel >= 0.0, "rolling_decel", "must be >= 0", rolling_decel);
  v.check(linear_damping >= 0.0, "linear_damping", "must be >= 0", linear_damping);
  v.check(restitution_threshold >= 0.0, "restitution_threshold", "must be >= 0",
          restitution_threshold);
}

void ScatterDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(count >= 0 && count <= kMaxBalls, "count", "must be in [0, 1000] (with the balls listed)", count);
  v.check(wall_margin >= 0.0, "wall_margin", "must be >= 0", wall_margin);
  v.check(min_separation >= 0.0, "min_separation", "must be >= 0", min_separation);
  v.check(keep_out >= 0.0, "keep_out", "must be >= 0", keep_out);
  v.check(max_attempts > 0, "max_attempts", "must be > 0", max_attempts);
}

static double clearanceToObstacle(const ObstacleDef& o, const Eigen::Vector2d& p) {
  if (o.shape == ObstacleDef::Shape::Circle) return (p - o.position).norm() - o.radius;
  const Eigen::Vector2d d = p - o.position;
  const double c = std::cos(o.angle), s = std::sin(o.angle);
  const Eigen::Vector2d local{c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  const Eigen::Vector2d outside = (local.cwiseAbs() - o.half_extents).cwiseMax(0.0);
  return outside.norm();
}

std::vector<Eigen::Vector2d> scatterBalls(const ScatterDef& def, const ArenaDef& arena,
                                          const Pose2& start, const std::vector<BallSpawn>& existing,
                                          Rng& rng) {
  std::vector<Eigen::Vector2d> placed;
  placed.reserve(static_cast<std::size_t>(def.count));
  const double hx = 0.5 * arena.size_x - def.wall_margin;
  const double hy = 0.5 * arena.size_y - def.wall_margin;
  const double sep2 = def.min_separation * def.min_separation;
  auto clear = [&](const Eigen::Vector2d& p) {
    if ((p - start.position).norm() < def.keep_out || p.norm() < std::max(def.keep_out, arena.bin_radius))
      return false;
    for (const auto& o : arena.obstacles)
      if (clearanceToObstacle(o, p) < def.min_separation) return false;
    for (const auto& b : existing)
      if ((b.position - p).squaredNorm() < sep2) return false;
    for (const auto& q : placed)
      if ((q - p).squaredNorm() < sep2) return false;
    return true;
  };
  int attempts = 0;
  while (static_cast<int>(placed.size()) < def.count) {
    if (++attempts > def.max_attempts)
      throw ConfigError("scatter.count", "cannot place " + std::to_string(def.count) +
                                             " balls with these separations in this arena (placed " +
                                             std::to_string(placed.size()) + ")");
    const Eigen::Vector2d p{rng.uniform(-hx, hx), rng.uniform(-hy, hy)};
    if (clear(p)) placed.push_back(p);
  }
  return placed;
}

b2Body* createBallBody(b2World& world, const BallDef& def, BallId id, const BallSpawn& spawn) {
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = toB2(spawn.position);
  bd.linearVelocity = toB2(spawn.velocity);
  bd.linearDamping = static_cast<float>(def.linear_damping);
  bd.fixedRotation = true;
  bd.bullet = false;
  b2Body* body = world.CreateBody(&bd);

  b2CircleShape circle;
  circle.m_radius = toB2(def.radius);
  const double area_units = kPi * static_cast<double>(circle.m_radius) * static_cast<double>(circle.m_radius);
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = static_cast<float>(def.mass / area_units);
  fd.restitution = static_cast<float>(def.restitution);
  fd.friction = static_cast<float>(def.friction);
  fd.restitutionThreshold = toB2(def.restitution_threshold);
  fd.userData.pointer = FixtureTag{FixtureKind::Ball, id}.pack();
  body->CreateFixture(&fd);
  return body;
}

}  // namespace hil::plant
