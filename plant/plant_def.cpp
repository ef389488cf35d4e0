#include "plant/plant_def.hpp"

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
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const std::string where = v.path("balls") + "[" + std::to_string(i) + "]";
    if (!arena.contains(balls[i].position, ball.radius))
      throw ConfigError(where + ".position", "outside the arena");
    if (!balls[i].velocity.allFinite()) throw ConfigError(where + ".velocity", "must be finite");
  }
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
