// Cost of one plant step (1 ms) while the chassis sweeps through a field of balls, and of a
// whole 100 s run of the 16-ball world. Run: build/perf/hil_perf_plant (see BENCHMARKS.md).

#include <cmath>

#include <benchmark/benchmark.h>

#include "plant/plant.hpp"

namespace {

using hil::SimTime;
using namespace hil::plant;

PlantDef field(int balls) {
  PlantDef def;
  def.scatter.count = balls;
  def.scatter.keep_out = 0.5;
  def.scatter.min_separation = balls > 500 ? 0.12 : 0.2;
  return def;
}

// Sweeping arcs through the field, reversing every 12 s, as a firmware might drive.
void command(Plant& plant, bool collect) {
  const SimTime t = plant.now();
  if (t.count() % 5000 == 0) {
    const double s = t.toSeconds();
    const double base = (static_cast<int>(s / 12.0) % 2 == 0) ? 120.0 : -60.0;
    const double turn = 40.0 * std::sin(0.7 * s);
    plant.commandWheels({base - turn, base + turn}, t);
  }
  if (collect) {
    const bool serving = std::fmod(t.toSeconds(), 20.0) > 15.0;
    plant.commandMechanisms({.brush = !serving, .turntable = true, .feed = serving, .serve_wheel = serving});
  }
}

void BM_PlantStep(benchmark::State& state) {
  Plant plant(field(static_cast<int>(state.range(0))), 1);
  for (auto _ : state) {
    command(plant, false);
    plant.step(plant.now(), kDefaultStep);
  }
  std::size_t awake = 0;
  for (const FloorBall& b : plant.truth().floor) awake += b.velocity.squaredNorm() > 0.0;
  state.counters["balls"] = static_cast<double>(plant.truth().floor.size());
  state.counters["moving_at_end"] = static_cast<double>(awake);
  state.counters["sim_s"] = plant.now().toSeconds();
}
BENCHMARK(BM_PlantStep)->Arg(16)->Arg(30)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The foundation goal: 100 s of the 16-ball world, collecting and serving, in < 0.3 s of CPU.
void BM_Simulate100s(benchmark::State& state) {
  for (auto _ : state) {
    Plant plant(field(static_cast<int>(state.range(0))), 1);
    while (plant.now() < SimTime::s(100)) {
      command(plant, true);
      plant.step(plant.now(), kDefaultStep);
    }
    benchmark::DoNotOptimize(plant.truth().captured);
  }
}
BENCHMARK(BM_Simulate100s)->Arg(16)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
