#include "firmware_iface/lockstep.hpp"

#include <atomic>
#include <cstring>
#include <thread>

#include <gtest/gtest.h>

#include "firmware/core/lockstep.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace hil::fwif {
namespace {

using namespace std::chrono_literals;
using namespace hil::time_literals;

fw::Frame toFw(const CanFrame& f) {
  fw::Frame g;
  g.id = f.id;
  g.extended = f.extended;
  g.len = f.len;
  std::memcpy(g.data, f.data.data(), 8);
  return g;
}

CanFrame fromFw(const fw::Frame& g) {
  CanFrame f;
  f.id = g.id;
  f.extended = g.extended;
  f.len = g.len;
  std::memcpy(f.data.data(), g.data, 8);
  return f;
}

// A stand-in firmware: on each SYNC it sends one wheel command and asks to wake 5 ms later;
// `hang_after` SYNCs it stops answering; a frame with id 0x7FF makes it exit.
void fakeFirmware(Transport& link, const Catalogue& cat, int hang_after = -1) {
  int syncs = 0;
  for (;;) {
    const Received r = link.receive(2s);
    if (r.status != IoStatus::Ok || r.frame.id == 0x7FF) return;
    std::uint64_t t = 0;
    if (!fw::parseSync(toFw(r.frame), t)) continue;
    if (++syncs == hang_after) {
      std::this_thread::sleep_for(300ms);
      return;
    }
    CanFrame cmd;
    cat.encode(Group::WheelCmd, {static_cast<double>(t % 1000), 0.0, static_cast<double>(syncs % 256)}, cmd);
    link.send(cmd);
    link.send(fromFw(fw::makeStepDone(t, 5000)));
  }
}

TEST(Lockstep, StepsAndCollectsTheFirmwaresFramesOverEveryLink) {
  const Catalogue cat = Catalogue::robot();
  InprocHub hub;
  auto [ua, ub] = UnixTransport::pair();
  std::unique_ptr<Transport> ia = hub.open("fw"), ib = hub.open("fw");
  for (auto [bench_end, fw_end] : {std::pair<Transport*, Transport*>{ia.get(), ib.get()}, {ua.get(), ub.get()}}) {
    std::thread firmware(fakeFirmware, std::ref(*fw_end), std::cref(cat), -1);
    LockstepBench bench(*bench_end, cat);
    CanFrame enc;
    cat.encode(Group::Encoders, {10, 20}, enc);
    for (SimTime t = 0_ms; t < 100_ms; t += 5_ms) {
      const StepOutcome o = bench.step(t, std::span(&enc, 1));
      ASSERT_EQ(o.status, StepOutcome::Status::Done) << bench_end->url() << " at " << t.str();
      ASSERT_EQ(o.from_firmware.size(), 1u);
      Group g{};
      GroupValues v{};
      ASSERT_EQ(cat.decode(o.from_firmware[0], g, v), DecodeStatus::Ok);
      EXPECT_EQ(g, Group::WheelCmd);
      EXPECT_NEAR(v[0], static_cast<double>(t.count() % 1000), 0.05);
      EXPECT_EQ(o.next_wakeup, t + 5_ms);
      EXPECT_EQ(bench.lastReached(), t);
    }
    EXPECT_EQ(bench.exchanges(), 20u);
    CanFrame quit;
    quit.id = 0x7FF;
    bench_end->send(quit);
    firmware.join();
  }
}

TEST(Lockstep, HungFirmwareIsATimeoutWithTheLastTimeReached) {
  const Catalogue cat = Catalogue::robot();
  auto [bench_end, fw_end] = UnixTransport::pair();
  std::thread firmware(fakeFirmware, std::ref(*fw_end), std::cref(cat), 3);
  LockstepBench bench(*bench_end, cat, {.step_timeout = 100ms});
  EXPECT_EQ(bench.step(0_ms, {}).status, StepOutcome::Status::Done);
  EXPECT_EQ(bench.step(7_ms, {}).status, StepOutcome::Status::Done);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(bench.step(9_ms, {}).status, StepOutcome::Status::Timeout);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  EXPECT_EQ(bench.lastReached(), 7_ms);
  firmware.join();
}

TEST(Lockstep, CrashedFirmwareClosesTheStep) {
  const Catalogue cat = Catalogue::robot();
  auto [bench_end, fw_end] = UnixTransport::pair();
  LockstepBench bench(*bench_end, cat);
  fw_end.reset();  // the process died
  const StepOutcome o = bench.step(0_ms, {});
  EXPECT_EQ(o.status, StepOutcome::Status::Closed);
}

TEST(Lockstep, IgnoresAStepDoneForAnotherTime) {
  const Catalogue cat = Catalogue::robot();
  auto [bench_end, fw_end] = UnixTransport::pair();
  fw_end->send(fromFw(fw::makeStepDone(123, 0)));  // late answer to an old SYNC
  fw_end->send(fromFw(fw::makeStepDone(2000, fw::kNoWakeup)));
  LockstepBench bench(*bench_end, cat);
  const StepOutcome o = bench.step(2_ms, {});
  EXPECT_EQ(o.status, StepOutcome::Status::Done);
  EXPECT_EQ(o.next_wakeup, SimTime::max());
  EXPECT_EQ(bench.staleStepDones(), 1u);
}

TEST(Lockstep, FirmwareSideFramesAgreeWithTheBenchCodec) {
  const Catalogue cat = Catalogue::robot();
  for (std::uint64_t t : {0ull, 1ull, 5000ull, (1ull << 40) - 1}) {
    CanFrame sync;
    cat.encode(Group::Sync, {static_cast<double>(t)}, sync);
    std::uint64_t parsed = 0;
    ASSERT_TRUE(fw::parseSync(toFw(sync), parsed));
    EXPECT_EQ(parsed, t);
    Group g{};
    GroupValues v{};
    ASSERT_EQ(cat.decode(fromFw(fw::makeStepDone(t, 70000000)), g, v), DecodeStatus::Ok);
    EXPECT_EQ(g, Group::StepDone);
    EXPECT_EQ(v[0], static_cast<double>(t));
    EXPECT_EQ(v[1], static_cast<double>(fw::kNoWakeup));  // saturated
  }
}

}  // namespace
}  // namespace hil::fwif
