// Latched delivery against exact, over each link the reference firmware can sit on: inproc://
// (polled in the bench's thread), unix:// and slcan:// over a pty (each with the firmware in a
// thread of its own, as on a board). Latched, the bench stops only at the firmware's wake-ups,
// and the firmware must still send the same frames at the same simulated times. SocketCAN runs
// the same way in the vcan VM (tests/vcan/end_to_end.sh, latched as the firmware declares).

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "bench/closed_loop.hpp"
#include "firmware/targets/link/linked_firmware.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/link_url.hpp"
#include "firmware_iface/slcan_transport.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace hil::bench {
namespace {

using namespace std::chrono_literals;

struct Link {
  std::unique_ptr<fwif::Transport> bench, firmware;
  std::shared_ptr<void> keep;
};

Link makeLink(const std::string& kind) {
  Link l;
  if (kind == "inproc") {
    auto hub = std::make_shared<fwif::InprocHub>();
    l.bench = hub->open("fw");
    l.firmware = hub->open("fw");
    l.keep = hub;
  } else if (kind == "unix") {
    auto [a, b] = fwif::UnixTransport::pair();
    l.bench = std::move(a);
    l.firmware = std::move(b);
  } else {  // slcan: the bench opens the pty's slave by path (termios), the firmware is the device
    int master = -1, slave = -1;
    char name[128];
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
    l.bench = std::make_unique<fwif::SlcanTransport>(fwif::LinkUrl::parse(std::string("slcan://") + name + "?baud=921600"));
    ::close(slave);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    l.firmware = std::make_unique<fwif::SlcanTransport>(master, fwif::SlcanTransport::Role::Device, "slcan://ptmx");
  }
  return l;
}

// What the firmware sent, stop by stop, as text.
struct FirmwareFrames final : StopTap {
  std::vector<std::string> lines;
  void observe(const Observation& o) override {
    for (const fwif::CanFrame& f : o.received) lines.push_back(o.t.str() + " " + fwif::toCandump(f));
  }
};

// The reference firmware serving its end of a link on a thread of its own until stopped.
class FirmwareThread {
 public:
  explicit FirmwareThread(fwif::Transport& link) : fw_(link), thread_([this] { serve(); }) {}
  ~FirmwareThread() {
    stop_ = true;
    thread_.join();
  }

 private:
  void serve() {
    while (!stop_) {
      fwif::IoStatus status;
      if (fw_.hal().waitForFrame(10ms, status)) fw_.pollLockstep();
      else if (status == fwif::IoStatus::Closed) return;
    }
  }
  fwlink::LinkedFirmware fw_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Outcome {
  std::vector<std::string> frames;
  std::uint64_t stops = 0;
  int cleared = 0;
};

Outcome run(const std::string& kind, fwif::Delivery delivery, SimTime duration) {
  Link link = makeLink(kind);
  ClosedLoopDef def;
  def.seed = 3;
  def.plant.scatter.count = 3;
  def.lockstep.delivery = delivery;
  FirmwareFrames frames;
  Outcome out;
  auto drive = [&](ClosedLoop& loop) {
    loop.addTap(frames);
    EXPECT_EQ(loop.runUntil(duration), LoopEnd::Reached) << kind;
    out.stops = loop.stops();
    out.cleared = loop.plant().truth().cleared;
  };
  const fwif::Catalogue catalogue = fwif::Catalogue::robot();
  if (kind == "inproc") {
    fwlink::LinkedFirmware fw(*link.firmware);
    ClosedLoop loop(def, catalogue, *link.bench, &fw);
    drive(loop);
  } else {
    FirmwareThread fw(*link.firmware);
    ClosedLoop loop(def, catalogue, *link.bench);
    drive(loop);
  }
  out.frames = std::move(frames.lines);
  return out;
}

class Delivery : public ::testing::TestWithParam<std::string> {};

TEST_P(Delivery, LatchedGivesTheFramesOfExactAtTheFirmwaresWakeUpsOnly) {
  const SimTime duration = SimTime::s(20);
  const Outcome exact = run(GetParam(), fwif::Delivery::Exact, duration);
  const Outcome latched = run(GetParam(), fwif::Delivery::Latched, duration);
  ASSERT_GT(exact.frames.size(), 4000u);  // 20 s of WHEEL_CMD every 5 ms and the reports
  EXPECT_TRUE(latched.frames == exact.frames) << "the firmware's frames differ between latched and exact over " << GetParam();
  // Exact stops for every publish time (~410 per simulated second), latched only at the 5 ms cycle.
  EXPECT_GT(static_cast<double>(exact.stops) / duration.toSeconds(), 350.0);
  EXPECT_LE(static_cast<double>(latched.stops) / duration.toSeconds(), 201.0);
}

INSTANTIATE_TEST_SUITE_P(Links, Delivery, ::testing::Values("inproc", "unix", "slcan"));

}  // namespace
}  // namespace hil::bench
