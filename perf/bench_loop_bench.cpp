// Real-time factor of the closed loop (plant + sensors + firmware in lockstep, every frame
// through the codec): 16 balls scattered in the paper's field, 120 s simulated, with the
// reference firmware in-process (inproc://) and as a host process over unix://. The counter
// rtf is simulated seconds per wall second.

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <unistd.h>

#include "bench/closed_loop.hpp"
#include "bench/firmware_process.hpp"
#include "firmware/targets/link/linked_firmware.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace {

using namespace hil;
constexpr double kSimSeconds = 120.0;

bench::ClosedLoopDef sixteenBalls() {
  bench::ClosedLoopDef def;
  def.seed = 1;
  def.plant.scatter.count = 16;
  return def;
}

void report(benchmark::State& state, const bench::ClosedLoop& loop, std::chrono::steady_clock::time_point start) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state.counters["rtf"] = kSimSeconds / wall;
  state.counters["stops"] = static_cast<double>(loop.stops());
  state.counters["cleared"] = loop.plant().truth().cleared;
}

void BM_ClosedLoopInProcess(benchmark::State& state) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    fwif::InprocHub hub;
    auto bench_end = hub.open("fw");
    auto fw_end = hub.open("fw");
    fwlink::LinkedFirmware fw(*fw_end);
    bench::ClosedLoop loop(sixteenBalls(), cat, *bench_end, &fw);
    loop.runUntil(SimTime::seconds(kSimSeconds));
    report(state, loop, start);
  }
}
BENCHMARK(BM_ClosedLoopInProcess)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ClosedLoopHostProcessUnix(benchmark::State& state) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  const std::string path = "/tmp/hil_perf_" + std::to_string(::getpid()) + ".sock";
  const auto spin = std::chrono::microseconds(state.range(0));
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    fwif::UnixListener listener(path);
    hil::bench::ChildProcess child({HIL_FW_HOST, "unix://" + path + "?spin_us=" + std::to_string(spin.count())});
    auto link = listener.accept(std::chrono::seconds(10));
    if (!link) {
      state.SkipWithError("hil_fw_host did not connect");
      return;
    }
    link->setSpin(spin);
    bench::ClosedLoop loop(sixteenBalls(), cat, *link);
    loop.runUntil(SimTime::seconds(kSimSeconds));
    report(state, loop, start);
  }
}
// Argument: µs both ends spin before blocking (0: block at once; see UnixTransport::setSpin).
BENCHMARK(BM_ClosedLoopHostProcessUnix)->Arg(0)->Arg(50)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
