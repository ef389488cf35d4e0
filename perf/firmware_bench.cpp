// The reference firmware's cost on this host. The mission benchmarks replay the inputs of a real
// closed-loop run (16 balls, 120 s, in-process firmware, recorded once through the bench's frame
// log) into a fresh firmware through its lockstep loop, so each iteration does exactly the work
// the run did: frame handling (camera detections included), the 5 ms cycles, the output packing.
// Counters: ns_per_cycle (everything), cycle_ns (the cycle itself, by the firmware's own cycle
// counter: estimator + ball map upkeep + mission + outputs). The planning benchmarks time the GA
// on the paper's field sizes.

#include <benchmark/benchmark.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <vector>

#include "bench/closed_loop.hpp"
#include "bench/taps/frame_log_tap.hpp"
#include "firmware/core/axis_kalman.hpp"
#include "firmware/core/firmware.hpp"
#include "firmware/core/nn_pid.hpp"
#include "firmware/core/lockstep.hpp"
#include "firmware/core/planners.hpp"
#include "firmware/core/run_loops.hpp"
#include "firmware/targets/link/linked_firmware.hpp"
#include "firmware_iface/frame_log.hpp"
#include "firmware_iface/inproc_transport.hpp"

namespace {

using namespace hil;

struct Stop {
  std::uint64_t t_us;
  std::vector<fw::Frame> inputs;
};

// Every stop of a real run with the frames the firmware got before its SYNC.
std::vector<Stop> recordMission() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hil_perf_firmware";
  std::filesystem::create_directories(dir);
  {
    bench::ClosedLoopDef def;
    def.seed = 1;
    def.plant.scatter.count = 16;
    fwif::FrameLog log({dir / "frames.log", {}, {}});
    fwif::InprocHub hub;
    auto bench_end = hub.open("fw");
    auto fw_end = hub.open("fw");
    const fwif::Catalogue cat = fwif::Catalogue::robot();
    fwlink::LinkedFirmware fw(*fw_end);
    bench::ClosedLoop loop(def, cat, *bench_end, &fw);
    bench::FrameLogTap log_tap(log);
    loop.addTap(log_tap);
    loop.runUntil(SimTime::seconds(120.0));
    log.flush();
  }
  std::vector<Stop> stops;
  for (const fwif::LoggedFrame& f : fwif::readCandumpLog(dir / "frames.log")) {
    const auto t = static_cast<std::uint64_t>(f.time.count());
    if (stops.empty() || stops.back().t_us != t) stops.push_back({t, {}});
    if (f.channel == "f2b") continue;  // the firmware's own frames
    stops.back().inputs.push_back(fwlink::toFirmware(f.frame));
  }
  return stops;
}

const std::vector<Stop>& mission() {
  static const std::vector<Stop> stops = recordMission();
  return stops;
}

struct ReplayHal final : fw::Hal {
  std::deque<fw::Frame> rx;
  std::uint64_t micros() override { return 0; }
  bool receive(fw::Frame& out) override {
    if (rx.empty()) return false;
    out = rx.front();
    rx.pop_front();
    return true;
  }
  bool transmit(const fw::Frame&) override { return true; }
  std::uint32_t cycles() override {
    return static_cast<std::uint32_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  }
  std::uint32_t cyclesPerMicrosecond() override { return 1000; }
};

fw::Frame sync(std::uint64_t t) { return fw::msg::pack(fw::msg::Sync{.time_us = t}); }

void BM_FirmwareMissionReplay(benchmark::State& state) {
  const std::vector<Stop>& stops = mission();
  std::uint64_t cycles = 0, busy = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ReplayHal hal;
    auto firmware = std::make_unique<fw::Firmware>(fw::RobotConfig{}, hal);
    fw::LockstepLoop loop(hal);
    state.ResumeTiming();
    // The firmware asks to wake every 5 ms; stops with inputs come in between.
    std::uint64_t next_wake = 0;
    for (const Stop& s : stops) {
      while (next_wake < s.t_us) {
        hal.rx.push_back(sync(next_wake));
        loop.poll(*firmware);
        next_wake += fw::kCycleUs;
      }
      for (const fw::Frame& f : s.inputs) hal.rx.push_back(f);
      hal.rx.push_back(sync(s.t_us));
      loop.poll(*firmware);
      if (s.t_us == next_wake) next_wake += fw::kCycleUs;
    }
    cycles += firmware->cyclesRun();
    busy += firmware->busyCounts();
    benchmark::DoNotOptimize(firmware->estimator().position());
  }
  state.counters["cycles"] = static_cast<double>(cycles) / static_cast<double>(state.iterations());
  state.counters["ns_per_cycle"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cycle_ns"] = static_cast<double>(busy) / static_cast<double>(cycles);
}
BENCHMARK(BM_FirmwareMissionReplay)->Unit(benchmark::kMillisecond)->Iterations(3);

// The paper's Table 7 items, on this host: one network + PID update, one Kalman step (both axes).
void BM_NnPidUpdate(benchmark::State& state) {
  fw::NnPid pid(fw::NnPidDef{}, fw::trainedNnPidWeights());
  float e = 0.7f;
  for (auto _ : state) {
    const float u = pid.update(e);
    e = 0.7f - 0.001f * u;
    benchmark::DoNotOptimize(pid);
  }
}
BENCHMARK(BM_NnPidUpdate);

void BM_KalmanStepBothAxes(benchmark::State& state) {
  fw::AxisKalman x, y;
  float a = 0.1f;
  for (auto _ : state) {
    x.predict(a);
    y.predict(-a);
    x.updatePosition(0.5f);
    y.updatePosition(-0.5f);
    x.updateVelocity(0.2f);
    y.updateVelocity(-0.2f);
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(y);
  }
}
BENCHMARK(BM_KalmanStepBothAxes);

void BM_PlanGa(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), capacity = static_cast<int>(state.range(1));
  fw::Rng field(42);
  std::vector<fw::Point> balls(static_cast<std::size_t>(n));
  for (fw::Point& p : balls) p = {field.uniform() * 10.0f - 5.0f, field.uniform() * 10.0f - 5.0f};
  auto scratch = std::make_unique<fw::GaScratch>();
  std::uint32_t seed = 1;
  float length = 0.0f;
  for (auto _ : state) {
    fw::Rng rng(seed++);
    const fw::Route r = fw::planGa(balls.data(), n, capacity, fw::GaParams{}, rng, *scratch);
    benchmark::DoNotOptimize(r);  // on the struct: DoNotOptimize(float) read back garbage here (g++ 12, benchmark 1.7.1)
    length = r.length;
  }
  state.counters["route_m"] = length;
}
BENCHMARK(BM_PlanGa)->Args({16, 8})->Args({30, 10})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
