#include "determinism_scenario.hpp"

#include <cmath>

#include "common/hash.hpp"
#include "plant/plant.hpp"

namespace hil::plant::testing {

DeterminismResult runDeterminismScenario(std::uint64_t seed) {
  PlantDef def;
  def.scatter.count = 120;
  def.scatter.keep_out = 0.5;
  def.arena.obstacles.push_back({.position = {2.0, 2.0}, .radius = 0.03});
  def.arena.obstacles.push_back({.shape = ObstacleDef::Shape::Box, .position = {-2.5, 1.0},
                                 .half_extents = {0.3, 0.05}, .angle = 0.4});
  Plant plant(def, seed);
  Fnv1a history;
  int launched = 0, collisions = 0;
  const SimTime dt = kDefaultStep;
  for (SimTime t; t < SimTime::s(60); t += dt) {
    const double s = t.toSeconds();
    if (t.count() % 5000 == 0) {
      // Sweeping arcs, with a reversal every 12 s.
      const double base = (static_cast<int>(s / 12.0) % 2 == 0) ? 120.0 : -60.0;
      const double turn = 40.0 * std::sin(0.7 * s);
      plant.commandWheels({base - turn, base + turn}, t);
    }
    const bool serving = std::fmod(s, 20.0) > 15.0;
    plant.commandMechanisms({.brush = !serving, .turntable = true, .feed = serving, .serve_wheel = serving});
    plant.step(t, dt);
    for (const PlantEvent& e : plant.events()) {
      launched += e.kind == EventKind::BallLaunched;
      collisions += e.kind == EventKind::CollisionBegin;
      history.i64(e.time.count());
      history.u64(static_cast<std::uint64_t>(e.kind));
      history.u64(e.ball);
      history.f64(e.where.x());
      history.f64(e.where.y());
    }
    if (plant.truth().step % 100 == 0) history.u64(hashTruth(plant.truth()));
  }
  return {hashTruth(plant.truth()), history.digest(), plant.truth().captured, launched, collisions};
}

}  // namespace hil::plant::testing
