#pragma once
// Helpers shared by the plant tests: a bare arena, and running a plant with a callback per step.

#include <functional>

#include "common/units.hpp"
#include "plant/plant.hpp"

namespace hil::plant::testing {

// The default robot at the origin facing +y in an empty 10 m arena with no balls.
inline PlantDef emptyArena() {
  PlantDef def;
  def.scatter.count = 0;
  return def;
}

// Wheel rpm that makes the chassis roll at v (m/s) and turn at w (rad/s).
inline WheelCommand wheelsFor(const ChassisDef& c, double v, double w) {
  const double half = 0.5 * c.track_width;
  return {radPerSecToRpm((v - w * half) / c.wheel_radius), radPerSecToRpm((v + w * half) / c.wheel_radius)};
}

// Steps `plant` for `duration` in 1 ms steps, sending `cmd` every 5 ms (as the firmware does),
// and calls `each` after every step.
inline void drive(Plant& plant, const WheelCommand& cmd, SimTime duration,
                  const std::function<void(const Plant&)>& each = {}) {
  const SimTime end = plant.now() + duration;
  while (plant.now() < end) {
    if (plant.now().count() % 5000 == 0) plant.commandWheels(cmd, plant.now());
    plant.step(plant.now(), kDefaultStep);
    if (each) each(plant);
  }
}

inline int countEvents(const Plant& plant, EventKind kind) {
  int n = 0;
  for (const PlantEvent& e : plant.events()) n += e.kind == kind;
  return n;
}

}  // namespace hil::plant::testing
