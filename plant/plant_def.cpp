#include "plant/plant_def.hpp"

#include <cmath>

#include "common/error.hpp"

namespace hil::plant {

void PlantDef::validate(const std::string& at) const {
  const Validator v(at);
  arena.validate(v.path("arena"));
  ball.validate(v.path("ball"));
  scatter.validate(v.path("scatter"));
  chassis.validate(v.path("chassis"));
  collector.validate(v.path("collector"));
  storage.validate(v.path("storage"));
  serve.validate(v.path("serve"));
  v.check(balls.size() + static_cast<std::size_t>(scatter.count) <= static_cast<std::size_t>(kMaxBalls), "balls",
          "at most 1000 balls, listed and scattered together");
  // What Box2D would start inside a static body: pushed out at once, or stuck for good.
  const double robot_reach = 0.5 * std::hypot(chassis.length, chassis.width) + std::abs(chassis.footprint_offset);
  for (std::size_t k = 0; k < arena.obstacles.size(); ++k)
    if (arena.obstacles[k].clearance(start.position) < robot_reach)
      throw ConfigError(v.path("arena.obstacles") + "[" + std::to_string(k) + "]", "overlaps the robot at its start pose");
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const std::string where = v.path("balls") + "[" + std::to_string(i) + "]";
    for (std::size_t k = 0; k < arena.obstacles.size(); ++k)
      if (arena.obstacles[k].clearance(balls[i].position) < ball.radius)
        throw ConfigError(where + ".position", "overlaps arena.obstacles[" + std::to_string(k) + "]");
    if (!arena.contains(balls[i].position, ball.radius))
      throw ConfigError(where + ".position", "outside the arena");
    if (!balls[i].velocity.allFinite() || balls[i].velocity.norm() > 100.0)
      throw ConfigError(where + ".velocity", "must be finite and at most 100 m/s");
    for (std::size_t j = 0; j < i; ++j)  // Box2D pushes overlapping balls apart violently: a typo, not a scene
      if ((balls[i].position - balls[j].position).norm() < 2.0 * ball.radius)
        throw ConfigError(where + ".position", "overlaps balls[" + std::to_string(j) + "]");
  }
  v.check(std::isfinite(start.heading) && std::abs(start.heading) <= 1000.0, "start.heading_deg", "must be finite and within ±57 000°");
  v.check(arena.contains(start.position, 0.5 * chassis.width), "start",
          "the robot must start inside the arena");
  v.check(contact_release >= SimTime::zero(), "contact_release", "must be >= 0",
          contact_release.toSeconds());
  v.check(velocity_iterations >= 1 && velocity_iterations <= 100, "velocity_iterations",
          "must be in [1, 100]", velocity_iterations);
  v.check(position_iterations >= 1 && position_iterations <= 100, "position_iterations",
          "must be in [1, 100]", position_iterations);
}

}  // namespace hil::plant
