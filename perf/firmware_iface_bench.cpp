// Codec cost per frame and lockstep exchanges per second over inproc, unix and slcan (pty).
// Run: build/perf/hil_perf_firmware_iface (see BENCHMARKS.md).

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "firmware/core/lockstep.hpp"
#include "firmware/targets/link/link_hal.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/link_url.hpp"
#include "firmware_iface/lockstep.hpp"
#include "firmware_iface/slcan_transport.hpp"
#include "firmware_iface/socketcan_transport.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace {

using namespace hil::fwif;
using hil::SimTime;

void BM_CodecEncodeDecode(benchmark::State& state) {
  const Dbc dbc = parseDbc(robotDbcText());
  const Message& m = *dbc.find(state.range(0) == 0 ? "WHEEL_CMD" : "CAMERA_DETECTION");
  const SignalCodec codec(m);
  std::vector<double> in(m.signals.size()), out(m.signals.size());
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = 0.5 * (m.signals[i].minimum + m.signals[i].maximum);
  CanFrame f;
  for (auto _ : state) {
    codec.encode(in, f);
    codec.decode(f, out);
    benchmark::DoNotOptimize(out.data());
    in[0] += 1e-9;
  }
  state.SetLabel(m.name + ", " + std::to_string(m.signals.size()) + " signals");
}
BENCHMARK(BM_CodecEncodeDecode)->Arg(0)->Arg(1);

void BM_CatalogueEncodeDecode(benchmark::State& state) {
  const Catalogue cat = Catalogue::robot();
  GroupValues v{95.5, -20.2, 7}, back{};
  CanFrame f;
  Group g{};
  for (auto _ : state) {
    cat.encode(Group::WheelCmd, v, f);
    cat.decode(f, g, back);
    benchmark::DoNotOptimize(back.data());
  }
}
BENCHMARK(BM_CatalogueEncodeDecode);

// The firmware side of the loop: answers every SYNC with one command and STEP_DONE.
void firmwareLoop(Transport& link, std::atomic<bool>& stop) {
  const Catalogue cat = Catalogue::robot();
  while (!stop) {
    const Received r = link.receive(std::chrono::milliseconds(50));
    if (r.status == IoStatus::Closed) return;
    if (r.status != IoStatus::Ok || r.frame.fd) continue;
    std::uint64_t t = 0;
    if (!fw::parseSync(hil::fwlink::toFirmware(r.frame), t)) continue;
    CanFrame cmd;
    cat.encode(Group::WheelCmd, {100.0, 100.0, 0.0}, cmd);
    CanFrame out[2] = {cmd, hil::fwlink::fromFirmware(fw::makeStepDone(t, 5000))};
    link.sendAll(out);
  }
}

struct Pair {
  std::unique_ptr<Transport> bench, firmware;
  std::shared_ptr<void> keep;
};

Pair makePair(int kind) {
  Pair p;
  if (kind == 0) {
    auto hub = std::make_shared<InprocHub>();
    p.bench = hub->open("bench");
    p.firmware = hub->open("bench");
    p.keep = hub;
  } else if (kind == 1 || kind == 3) {
    auto [a, b] = UnixTransport::pair();
    if (kind == 3) a->setSpin(std::chrono::microseconds(50)), b->setSpin(std::chrono::microseconds(50));
    p.bench = std::move(a);
    p.firmware = std::move(b);
  } else if (kind == 4) {  // only where SocketCAN and vcan0 exist: the vcan VM
    p.bench = std::make_unique<SocketCanTransport>(LinkUrl::parse("socketcan://vcan0"));
    p.firmware = std::make_unique<SocketCanTransport>(LinkUrl::parse("socketcan://vcan0"));
  } else {
    int master = -1, slave = -1;
    char name[128];
    openpty(&master, &slave, name, nullptr, nullptr);
    p.bench = std::make_unique<SlcanTransport>(LinkUrl::parse(std::string("slcan://") + name));
    close(slave);
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    p.firmware = std::make_unique<SlcanTransport>(master, SlcanTransport::Role::Device, "slcan://ptmx");
  }
  return p;
}

void BM_LockstepExchange(benchmark::State& state) {
  static const char* kNames[] = {"inproc", "unix", "slcan-pty", "unix, spin 50 us", "socketcan vcan0"};
  std::string why;
  if (state.range(0) == 4 && !SocketCanTransport::available(&why)) {
    state.SkipWithError(("SocketCAN unavailable: " + why + " (run it in scripts/vcan-vm)").c_str());
    return;
  }
  Pair p = makePair(static_cast<int>(state.range(0)));
  std::atomic<bool> stop{false};
  std::thread firmware(firmwareLoop, std::ref(*p.firmware), std::ref(stop));
  const Catalogue cat = Catalogue::robot();
  LockstepBench bench(*p.bench, cat);
  CanFrame enc;
  cat.encode(Group::Encoders, {1, 2}, enc);
  SimTime t;
  std::int64_t failed = 0;
  for (auto _ : state) {
    failed += bench.step(t, std::span(&enc, 1)).status != StepOutcome::Status::Done;
    t += SimTime::ms(5);
  }
  stop = true;
  firmware.join();
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(kNames[state.range(0)]);
  state.counters["failed"] = static_cast<double>(failed);
}
BENCHMARK(BM_LockstepExchange)->Arg(0)->Arg(1)->Arg(3)->Arg(2)->Arg(4)->UseRealTime()->MinTime(1.0);

// The floor: one 16-byte datagram each way between two threads, blocking.
void BM_RawUnixRoundTrip(benchmark::State& state) {
  auto [a, b] = UnixTransport::pair();
  std::atomic<bool> stop{false};
  std::thread peer([&, fd = b->fd()] {
    char c[72];
    while (!stop)
      if (::recv(fd, c, sizeof c, 0) > 0) ::send(fd, c, 16, MSG_NOSIGNAL);
  });
  char buf[72] = {};
  for (auto _ : state) {
    ::send(a->fd(), buf, 16, MSG_NOSIGNAL);
    ::recv(a->fd(), buf, sizeof buf, 0);
  }
  stop = true;
  ::send(a->fd(), buf, 16, MSG_NOSIGNAL);
  peer.join();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RawUnixRoundTrip)->UseRealTime()->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
