// Cost of the whole sensor suite per simulated second with 16 and 100 balls in the camera's
// view, and of the 16-ball world plus sensors for 100 s. Run: build/perf/hil_perf_sensors.

#include <cmath>

#include <benchmark/benchmark.h>

#include "plant/plant.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace {

using hil::SimTime;
using namespace hil::plant;
using namespace hil::sensors;

// Balls fanned out ahead of the robot (at the origin facing +y), inside the camera's view.
PlantDef ballsInView(int n) {
  PlantDef def;
  for (int i = 0; i < n; ++i) {
    const double d = 0.9 + 3.2 * (i + 0.5) / n;             // m ahead
    const double side = d * 0.45 * std::sin(1.7 * i);         // within ±24°
    def.balls.push_back({{side, d}, {0.0, 0.0}});
  }
  return def;
}

void BM_SensorSuitePerSimSecond(benchmark::State& state) {
  const Plant plant(ballsInView(static_cast<int>(state.range(0))), 1);
  SensorSuite suite(SensorSuiteDef{}, plant.def(), 1);
  Truth truth = plant.truth();
  std::size_t detections = 0, frames = 0;
  for (auto _ : state) {
    for (int ms = 0; ms < 1000; ++ms) {
      for (const SensorSample& s : suite.update(truth))
        if (const auto* f = std::get_if<CameraFrame>(&s)) {
          detections += f->detections.size();
          ++frames;
        }
      truth.time += kDefaultStep;
    }
  }
  state.counters["detections_per_frame"] = static_cast<double>(detections) / static_cast<double>(frames);
}
BENCHMARK(BM_SensorSuitePerSimSecond)->Arg(16)->Arg(100)->Unit(benchmark::kMicrosecond);

// The 16-ball world driving arcs through the field for 100 s, with every sensor (arg 1) or
// without (arg 0), so the ratio comes from one run.
void BM_PlantWithSensors100s(benchmark::State& state) {
  const bool sensors = state.range(0) != 0;
  for (auto _ : state) {
    PlantDef def;
    def.scatter.count = 16;
    def.scatter.keep_out = 0.5;
    Plant plant(def, 1);
    SensorSuite suite(SensorSuiteDef{}, plant.def(), 1);
    std::size_t samples = suite.update(plant.truth()).size();
    while (plant.now() < SimTime::s(100)) {
      if (plant.now().count() % 5000 == 0) {
        const double s = plant.now().toSeconds();
        const double turn = 40.0 * std::sin(0.7 * s);
        plant.commandWheels({100.0 - turn, 100.0 + turn}, plant.now());
      }
      plant.step(plant.now(), kDefaultStep);
      if (sensors) samples += suite.update(plant.truth()).size();
    }
    benchmark::DoNotOptimize(samples);
  }
}
BENCHMARK(BM_PlantWithSensors100s)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
