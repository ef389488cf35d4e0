// Lockstep delivery: stops per simulated second and real-time factor of a full
// `paper_16_balls.yaml` run (13 checks, no files written) in exact and latched delivery, with the
// reference firmware in-process (inproc://) and as hil_fw_host over blocking unix://; and the
// limit, the same world's plant and sensors alone (every sample encoded as frames) driven by the
// commands the in-process firmware sent, replayed at their times. Counters: rtf (simulated
// seconds per wall second), stops_per_s (per simulated second), marks_per_stop (TIME_MARKs).

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "bench/run.hpp"
#include "bench/scenario.hpp"
#include "bench/sensor_frames.hpp"
#include "bench/taps/end_conditions.hpp"
#include "firmware/targets/link/linked_firmware.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "plant/plant.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace {

using namespace hil;

bench::Scenario paper16() { return bench::loadScenario(std::string(HIL_SOURCE_DIR) + "/bench/scenarios/paper_16_balls.yaml"); }

// Argument 0: 0 in-process, 1 hil_fw_host over blocking unix://; argument 1: 0 exact, 1 latched.
void BM_Paper16Run(benchmark::State& state) {
  bench::Scenario s = paper16();
  if (state.range(0) == 1) s.firmware = bench::parseFirmwareSpec(std::string("exec:") + HIL_FW_HOST);
  s.loop.lockstep.delivery = state.range(1) == 1 ? fwif::Delivery::Latched : fwif::Delivery::Exact;
  for (auto _ : state) {
    const bench::RunResult r = bench::runScenario(s, {});
    if (r.verdict != bench::Verdict::Pass) state.SkipWithError(("verdict " + std::string(bench::toString(r.verdict)) + ": " + r.reason).c_str());
    const double sim = r.reached.toSeconds();
    state.counters["rtf"] = sim / r.wall_seconds;
    state.counters["stops_per_s"] = static_cast<double>(r.stops) / sim;
    state.counters["marks_per_stop"] = static_cast<double>(r.time_marks) / static_cast<double>(r.stops);
    state.counters["sim_s"] = sim;
  }
}
BENCHMARK(BM_Paper16Run)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"unix", "latched"})->Unit(benchmark::kMillisecond)->Iterations(2);

struct TimedCommand {
  SimTime t;
  bool wheels;
  plant::WheelCommand wheel;
  plant::MechanismCommand mech;
};

// The commands an in-process run sent, at their stops, and the time it reached.
class CommandRecorder final : public bench::StopTap {
 public:
  void observe(const bench::Observation& o) override {
    for (const bench::DecodedFrame& d : o.from_firmware) {
      if (const auto w = d.as<fwif::views::WheelCmd>()) commands.push_back({o.t, true, {w->left_rpm, w->right_rpm}, {}});
      if (const auto m = d.as<fwif::views::MechCmd>()) commands.push_back({o.t, false, {}, {m->brush, m->turntable, m->feed, m->serve_wheel}});
    }
  }
  std::vector<TimedCommand> commands;
};

void BM_Paper16PlantAndSensorsAlone(benchmark::State& state) {
  const bench::Scenario s = paper16();
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  CommandRecorder rec;
  SimTime end;
  {
    fwif::InprocHub hub;
    auto bench_end = hub.open("fw");
    auto fw_end = hub.open("fw");
    fwlink::LinkedFirmware fw(*fw_end);
    bench::ClosedLoop loop(s.loop, cat, *bench_end, &fw);
    bench::StandbyEnd standby(s.end_after_standby);  // where the full run ends too
    loop.addTap(rec);
    loop.addTap(standby);
    loop.runUntil(s.duration);
    end = loop.plant().now();
  }
  std::vector<fwif::CanFrame> frames;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    plant::Plant plant(s.loop.plant, s.loop.seed);
    sensors::SensorSuite sensors(s.loop.sensors, s.loop.plant, s.loop.seed);
    std::size_t next = 0;
    while (plant.now() < end) {
      for (; next < rec.commands.size() && rec.commands[next].t <= plant.now(); ++next) {
        const TimedCommand& c = rec.commands[next];
        if (c.wheels) plant.commandWheels(c.wheel, c.t);
        else plant.commandMechanisms(c.mech);
      }
      plant.step(plant.now(), s.loop.step);
      frames.clear();
      for (const sensors::SensorSample& sample : sensors.update(plant.truth())) bench::appendFrames(sample, cat, frames);
      benchmark::DoNotOptimize(frames.data());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.counters["rtf"] = end.toSeconds() / wall;
    state.counters["sim_s"] = end.toSeconds();
    state.counters["cleared"] = plant.truth().cleared;
  }
}
BENCHMARK(BM_Paper16PlantAndSensorsAlone)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
