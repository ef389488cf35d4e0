#include "firmware_iface/lockstep.hpp"

#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "firmware/core/lockstep.hpp"
#include "firmware/targets/link/link_hal.hpp"
#include "common/error.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace hil::fwif {
namespace {

using namespace std::chrono_literals;
using namespace hil::time_literals;

using fwlink::fromFirmware;
using fwlink::toFirmware;

// A stand-in firmware: on each SYNC it sends one wheel command and asks to wake 5 ms later;
// `hang_after` SYNCs it stops answering; a frame with id 0x7FF makes it exit.
void fakeFirmware(Transport& link, const Catalogue& cat, int hang_after = -1) {
  int syncs = 0;
  for (;;) {
    const Received r = link.receive(2s);
    if (r.status != IoStatus::Ok || r.frame.id == 0x7FF) return;
    std::uint64_t t = 0;
    if (!fw::parseSync(toFirmware(r.frame), t)) continue;
    if (++syncs == hang_after) {
      std::this_thread::sleep_for(300ms);
      return;
    }
    CanFrame cmd;
    cat.encode(Group::WheelCmd, {static_cast<double>(t % 1000), 0.0, static_cast<double>(syncs % 256)}, cmd);
    link.send(cmd);
    link.send(fromFirmware(fw::makeStepDone(t, 5000)));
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
  fw_end->send(fromFirmware(fw::makeStepDone(123, 0)));  // late answer to an old SYNC
  fw_end->send(fromFirmware(fw::makeStepDoneWaitingForInput(2000)));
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
    ASSERT_TRUE(fw::parseSync(toFirmware(sync), parsed));
    EXPECT_EQ(parsed, t);
    Group g{};
    GroupValues v{};
    ASSERT_EQ(cat.decode(fromFirmware(fw::makeStepDone(t, 70000000)), g, v), DecodeStatus::Ok);
    EXPECT_EQ(g, Group::StepDone);
    EXPECT_EQ(v[0], static_cast<double>(t));
    EXPECT_EQ(v[1], static_cast<double>(fw::kNoWakeup - 1));  // as late as it can ask, not "never"
    ASSERT_EQ(cat.decode(fromFirmware(fw::makeStepDoneWaitingForInput(t)), g, v), DecodeStatus::Ok);
    EXPECT_EQ(v[1], static_cast<double>(fw::kNoWakeup));
  }
}

TEST(Lockstep, InProcessFirmwareRunsInTheBenchsThreadBetweenBeginAndFinish) {
  const Catalogue cat = Catalogue::robot();
  InprocHub hub;
  auto bench_end = hub.open("fw"), fw_end = hub.open("fw");
  LockstepBench bench(*bench_end, cat);
  for (SimTime t = 0_ms; t < 50_ms; t += 10_ms) {
    ASSERT_EQ(bench.begin(t, {}), StepOutcome::Status::Done);
    // The firmware's step, in this thread: read what is there, answer.
    for (Received r = fw_end->receive(0us); r.status == IoStatus::Ok; r = fw_end->receive(0us)) {
      std::uint64_t at = 0;
      if (fw::parseSync(toFirmware(r.frame), at)) fw_end->send(fromFirmware(fw::makeStepDone(at, 10000)));
    }
    const StepOutcome o = bench.finish();
    EXPECT_EQ(o.status, StepOutcome::Status::Done);
    EXPECT_EQ(o.next_wakeup, t + 10_ms);
  }
  EXPECT_THROW(bench.begin(5_ms, {}), std::invalid_argument);  // time never runs backwards
}

// The frames the bench sent for one stop, as the firmware's end read them (up to the SYNC).
std::vector<CanFrame> stopBatch(Transport& fw_end) {
  std::vector<CanFrame> got;
  for (;;) {
    const Received r = fw_end.receive(1s);
    if (r.status != IoStatus::Ok) return got;
    got.push_back(r.frame);
    std::uint64_t t = 0;
    if (fw::parseSync(toFirmware(r.frame), t)) return got;
  }
}

TEST(Lockstep, LatchedSendsTheStopsOwnGroupFirstUnmarkedAndATimeMarkBeforeEachEarlierGroupAndExactNone) {
  const Catalogue cat = Catalogue::robot();
  CanFrame enc, gyro;
  cat.encode(Group::Encoders, {10, 20}, enc);
  cat.encode(Group::ImuGyro, {0, 0, 0.1, 0}, gyro);
  const std::vector<TimedFrame> inputs{{1_ms, enc}, {2_ms, enc}, {2_ms, gyro}, {5_ms, enc}};
  for (const Delivery d : {Delivery::Exact, Delivery::Latched}) {
    auto [bench_end, fw_end] = UnixTransport::pair();
    LockstepBench bench(*bench_end, cat, {.delivery = d});
    EXPECT_EQ(bench.latched(), d == Delivery::Latched);
    fw_end->send(fromFirmware(fw::makeStepDone(5000, 5000)));
    ASSERT_EQ(bench.begin(5_ms, inputs), StepOutcome::Status::Done);
    ASSERT_EQ(bench.finish().status, StepOutcome::Status::Done);
    std::vector<std::string> sent;
    for (const CanFrame& f : stopBatch(*fw_end)) {
      std::uint64_t t = 0;
      if (fw::parseTimeMark(toFirmware(f), t)) sent.push_back("mark " + std::to_string(t));
      else if (fw::parseSync(toFirmware(f), t)) sent.push_back("sync " + std::to_string(t));
      else sent.push_back(f.id == enc.id ? "enc" : "gyro");
    }
    const std::vector<std::string> want =
        d == Delivery::Latched
            ? std::vector<std::string>{"enc", "mark 1000", "enc", "mark 2000", "enc", "gyro", "sync 5000"}
            : std::vector<std::string>{"enc", "enc", "gyro", "enc", "sync 5000"};
    EXPECT_EQ(sent, want);
    EXPECT_EQ(bench.timeMarks(), d == Delivery::Latched ? 2u : 0u);
  }
}

TEST(Lockstep, DeliversLatchedFromTheStopAfterTheFirmwareDeclaresIt) {
  const Catalogue cat = Catalogue::robot();
  auto [bench_end, fw_end] = UnixTransport::pair();
  LockstepBench bench(*bench_end, cat);  // Declared: exact until the firmware says otherwise
  EXPECT_FALSE(bench.latched());
  EXPECT_FALSE(bench.declared().has_value());
  fw_end->send(fromFirmware(fw::msg::pack(fw::msg::LockstepMode{.delivery = fw::msg::LockstepMode::Delivery::Latched})));
  fw_end->send(fromFirmware(fw::makeStepDone(0, 5000)));
  const StepOutcome o = bench.step(0_ms, {});
  ASSERT_EQ(o.status, StepOutcome::Status::Done);
  EXPECT_EQ(o.from_firmware.size(), 1u);  // the declaration is one of the firmware's frames
  EXPECT_EQ(bench.declared(), Delivery::Latched);
  EXPECT_TRUE(bench.latched());
  LockstepBench forced(*bench_end, cat, {.delivery = Delivery::Exact});
  fw_end->send(fromFirmware(fw::msg::pack(fw::msg::LockstepMode{.delivery = fw::msg::LockstepMode::Delivery::Latched})));
  fw_end->send(fromFirmware(fw::makeStepDone(0, 5000)));
  ASSERT_EQ(forced.step(0_ms, {}).status, StepOutcome::Status::Done);
  EXPECT_EQ(forced.declared(), Delivery::Latched);
  EXPECT_FALSE(forced.latched());  // the scenario's choice wins
}

TEST(Lockstep, RefusesAnInputPublishedAfterItsStop) {
  const Catalogue cat = Catalogue::robot();
  auto [bench_end, fw_end] = UnixTransport::pair();
  LockstepBench bench(*bench_end, cat, {.delivery = Delivery::Latched});
  const std::vector<TimedFrame> late{{6_ms, CanFrame{}}};
  EXPECT_THROW(bench.begin(5_ms, late), std::invalid_argument);
}

TEST(Lockstep, RefusesACatalogueWithoutSyncAndStepDone) {
  Dbc dbc = parseDbc("BO_ 1 WHEELS: 4 F\n SG_ L : 0|16@1- (1,0) [-1000|1000] \"rpm\" B\n"
                     " SG_ R : 16|16@1- (1,0) [-1000|1000] \"rpm\" B\n");
  const Catalogue cat(std::move(dbc), parseSignalMap("version: 1\nsignals:\n  wheel_cmd.left_rpm: WHEELS.L\n"
                                                     "  wheel_cmd.right_rpm: WHEELS.R\n"));
  auto [a, b] = UnixTransport::pair();
  EXPECT_THROW(LockstepBench(*a, cat), ConfigError);
}

// A firmware's own catalogue: wheels, and SYNC and STEP_DONE as TICK and TOCK with a `bits`-wide
// time (at most 40: TOCK's wake-up follows in the same 8 bytes); no TIME_MARK, no LOCKSTEP_MODE.
Catalogue tickTockCatalogue(int bits) {
  const std::string b = std::to_string(bits), max = std::to_string((std::uint64_t{1} << bits) - 1);
  Dbc dbc = parseDbc(
      "BO_ 1 WHEELS: 4 F\n SG_ L : 0|16@1- (1,0) [-1000|1000] \"rpm\" B\n SG_ R : 16|16@1- (1,0) [-1000|1000] \"rpm\" B\n"
      "BO_ 2 TICK: " + std::to_string(bits / 8) + " B\n SG_ T : 0|" + b + "@1+ (1,0) [0|" + max + "] \"us\" F\n"
      "BO_ 3 TOCK: 8 F\n SG_ T : 0|" + b + "@1+ (1,0) [0|" + max + "] \"us\" B\n SG_ W : " + b +
      "|24@1+ (1,0) [0|16777215] \"us\" B\n");
  return Catalogue(std::move(dbc), parseSignalMap("version: 1\nsignals:\n  wheel_cmd.left_rpm: WHEELS.L\n"
                                                  "  wheel_cmd.right_rpm: WHEELS.R\n  sync.time_us: TICK.T\n"
                                                  "  step_done.time_us: TOCK.T\n  step_done.next_wakeup_us: TOCK.W\n"));
}

TEST(Lockstep, RefusesToForceLatchedOnACatalogueWithoutTimeMark) {
  const Catalogue cat = tickTockCatalogue(40);
  auto [a, b] = UnixTransport::pair();
  EXPECT_NO_THROW(LockstepBench(*a, cat));  // declared: it stays exact, whatever the firmware says
  try {
    LockstepBench bench(*a, cat, {.delivery = Delivery::Latched});
    ADD_FAILURE() << "forced latched without TIME_MARK";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lockstep.delivery"), std::string::npos) << e.what();
  }
}

TEST(Lockstep, TimeWrapsAtTheWidthOfTheBoundField) {
  // A firmware whose SYNC carries a 32-bit microsecond time: it wraps after 71.6 minutes.
  const Catalogue cat = tickTockCatalogue(32);
  auto [bench_end, fw_end] = UnixTransport::pair();
  LockstepBench bench(*bench_end, cat);
  const SimTime t = SimTime::us((std::int64_t{1} << 32) + 1234);  // past the wrap
  CanFrame done;
  cat.encode(Group::StepDone, {1234.0, 500.0}, done);
  fw_end->send(done);
  const StepOutcome o = bench.step(t, {});
  EXPECT_EQ(o.status, StepOutcome::Status::Done);
  EXPECT_EQ(o.next_wakeup, t + 500_us);
  const Received sync = fw_end->receive(1s);
  ASSERT_EQ(sync.status, IoStatus::Ok);
  Group g{};
  GroupValues v{};
  ASSERT_EQ(cat.decode(sync.frame, g, v), DecodeStatus::Ok);
  EXPECT_EQ(v[0], 1234.0);
}

}  // namespace
}  // namespace hil::fwif
