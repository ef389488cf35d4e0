#include "bench/closed_loop.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "common/units.hpp"

#include "firmware/targets/link/linked_firmware.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/unix_transport.hpp"
#include "bench/firmware_process.hpp"
#include "plant/truth.hpp"

namespace hil::bench {
namespace {

using namespace std::chrono_literals;

ClosedLoopDef threeBalls(std::uint64_t seed = 1) {
  ClosedLoopDef def;
  def.seed = seed;
  def.plant.scatter.count = 3;
  return def;
}

// The reference firmware in this thread over inproc://, with the bench's end of the link.
struct InProcess {
  fwif::InprocHub hub;
  std::unique_ptr<fwif::Transport> bench_end = hub.open("fw"), fw_end = hub.open("fw");
  fwlink::LinkedFirmware fw{*fw_end};
};

// Records what every stop showed it.
struct Recorder final : StopTap {
  std::vector<SimTime> stops;
  std::size_t encoder_frames = 0, wheel_commands = 0;
  void observe(const Observation& o) override {
    stops.push_back(o.t);
    for (const fwif::TimedFrame& f : o.to_firmware) encoder_frames += f.frame.id == 0x100;
    for (const DecodedFrame& d : o.from_firmware) wheel_commands += d.group == fwif::Group::WheelCmd;
  }
};

// Ends the run at the first stop at or after `at`.
struct EndAt final : StopTap {
  SimTime at;
  bool ended = false;
  explicit EndAt(SimTime t) : at(t) {}
  void observe(const Observation& o) override { ended = o.t >= at; }
  bool endsRun() const override { return ended; }
};

// Drops every ENCODERS frame on the way to the firmware.
struct NoEncoders final : faults::FrameInterceptor {
  void frames(SimTime, std::vector<fwif::CanFrame>& f) override {
    f.erase(std::remove_if(f.begin(), f.end(), [](const fwif::CanFrame& c) { return c.id == 0x100; }), f.end());
  }
};

std::string socketPath(const char* name) { return "/tmp/hil_" + std::to_string(::getpid()) + "_" + name + ".sock"; }

TEST(ClosedLoop, ReferenceFirmwareCollectsAndServesThreeBallsInProcess) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  InProcess ip;
  ClosedLoop loop(threeBalls(), cat, *ip.bench_end, &ip.fw);
  ASSERT_EQ(loop.runUntil(SimTime::seconds(90.0)), LoopEnd::Reached);
  EXPECT_EQ(loop.plant().truth().captured, 3);
  EXPECT_EQ(loop.plant().truth().cleared, 3);
  EXPECT_GT(loop.firmware().wheel_commands, 17000u);  // one per 5 ms cycle over 90 s
  EXPECT_EQ(loop.firmware().unknown_frames, 0u);
  EXPECT_EQ(ip.fw.firmware().counters().bad_frames, 0u);
  ASSERT_TRUE(loop.firmware().pose.has_value());
}

TEST(ClosedLoop, EveryTapSeesEveryStopInOrderAndAnEndConditionEndsTheRunThere) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  InProcess ip;
  ClosedLoop loop(threeBalls(), cat, *ip.bench_end, &ip.fw);
  Recorder first, second;
  EndAt end(SimTime::ms(1500));
  loop.addTap(first);
  loop.addTap(end);
  loop.addTap(second);
  ASSERT_EQ(loop.runUntil(SimTime::s(5)), LoopEnd::Ended);
  EXPECT_EQ(first.stops.size(), loop.stops());
  EXPECT_EQ(first.stops, second.stops);  // the tap after the end condition saw the last stop too
  EXPECT_TRUE(std::is_sorted(first.stops.begin(), first.stops.end()));
  EXPECT_GE(first.stops.back(), SimTime::ms(1500));
  EXPECT_LT(first.stops.back(), SimTime::ms(1510));
  EXPECT_EQ(first.wheel_commands, loop.firmware().wheel_commands);
  EXPECT_GT(first.encoder_frames, 250u);  // 200 Hz for 1.5 s
}

TEST(ClosedLoop, AnInterceptorAtTheFrameBoundaryChangesWhatTheFirmwareIsSentAndTheTapsSee) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  InProcess ip;
  ClosedLoop loop(threeBalls(), cat, *ip.bench_end, &ip.fw);
  NoEncoders no_encoders;
  loop.boundaries().frame_to_firmware.push_back(&no_encoders);
  Recorder seen;
  loop.addTap(seen);
  ASSERT_EQ(loop.runUntil(SimTime::s(2)), LoopEnd::Reached);
  EXPECT_EQ(seen.encoder_frames, 0u);
  EXPECT_GT(seen.stops.size(), 100u);
}

TEST(ClosedLoop, ReferenceFirmwaresPoseEstimateFollowsTheTruth) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  InProcess ip;
  ClosedLoop loop(threeBalls(3), cat, *ip.bench_end, &ip.fw);
  double sum = 0.0, worst = 0.0, worst_heading = 0.0;
  int n = 0;
  for (int k = 1; k <= 600; ++k) {  // 60 s, compared every 100 ms once booted
    ASSERT_EQ(loop.runUntil(SimTime::ms(100 * k)), LoopEnd::Reached);
    if (k <= 20 || !loop.firmware().pose) continue;
    const auto& pose = *loop.firmware().pose;
    const auto& truth = loop.plant().truth().chassis.pose;
    const double e = std::hypot(pose.x - truth.position.x(), pose.y - truth.position.y());
    sum += e;
    worst = std::max(worst, e);
    worst_heading = std::max(worst_heading, std::abs(std::remainder(pose.heading - truth.heading, 2.0 * kPi)));
    ++n;
  }
  const double mean = sum / n;
  std::printf("pose error over %d samples: mean %.3f m, max %.3f m, heading max %.4f rad\n", n, mean, worst, worst_heading);
  // GNSS with a 0.15 m-per-axis Gauss–Markov bias and R = 3 m² (the paper's) bounds what fusion can do.
  EXPECT_LT(mean, 0.30);
  EXPECT_LT(worst, 0.60);
  EXPECT_LT(worst_heading, 0.06);
}

struct HostRun {
  fwif::UnixListener listener;
  ChildProcess child;
  std::unique_ptr<fwif::Transport> link;
  explicit HostRun(const std::string& path)
      : listener(path), child({HIL_FW_HOST, "unix://" + path, "--verbose"}), link(listener.accept(10s)) {}
};

TEST(HostFirmware, HandshakesOverUnixRunsLockstepAndExitsCleanlyOnSigterm) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  HostRun host(socketPath("sigterm"));
  ASSERT_NE(host.link, nullptr) << host.child.stderrText();
  ClosedLoop loop(threeBalls(), cat, *host.link);
  ASSERT_EQ(loop.runUntil(SimTime::seconds(5.0)), LoopEnd::Reached) << host.child.stderrText();
  EXPECT_GE(loop.lastReached(), SimTime::seconds(4.99));
  EXPECT_GE(loop.firmware().wheel_commands, 999u);
  ASSERT_TRUE(loop.firmware().state.has_value());
  EXPECT_TRUE(loop.firmware().in(FirmwareState::State::Scan));  // booted and looking around
  host.child.signal(SIGTERM);
  EXPECT_EQ(host.child.wait(5s), 0) << host.child.stderrText();
  EXPECT_NE(host.child.stderrText().find("cycles"), std::string::npos);
}

TEST(HostFirmware, DrivesThePlantExactlyAsTheInProcessFirmwareDoes) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  InProcess ip;
  ClosedLoop in_process(threeBalls(7), cat, *ip.bench_end, &ip.fw);
  ASSERT_EQ(in_process.runUntil(SimTime::seconds(20.0)), LoopEnd::Reached);

  HostRun host(socketPath("same"));
  ASSERT_NE(host.link, nullptr);
  ClosedLoop hosted(threeBalls(7), cat, *host.link);
  ASSERT_EQ(hosted.runUntil(SimTime::seconds(20.0)), LoopEnd::Reached);
  EXPECT_EQ(plant::hashTruth(hosted.plant().truth()), plant::hashTruth(in_process.plant().truth()));
  EXPECT_EQ(hosted.stops(), in_process.stops());
  EXPECT_EQ(hosted.firmware().wheel_commands, in_process.firmware().wheel_commands);
}

TEST(HostFirmware, AFirmwareThatStopsAnsweringEndsTheRunAsAHangAndOneThatDiesAsGone) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  HostRun host(socketPath("hang"));
  ASSERT_NE(host.link, nullptr);
  ClosedLoopDef def = threeBalls();
  def.lockstep.step_timeout = 300ms;
  ClosedLoop loop(def, cat, *host.link);
  ASSERT_EQ(loop.runUntil(SimTime::seconds(1.0)), LoopEnd::Reached);
  host.child.signal(SIGSTOP);
  EXPECT_EQ(loop.runUntil(SimTime::seconds(2.0)), LoopEnd::FirmwareHang);
  EXPECT_GE(loop.lastReached(), SimTime::seconds(1.0) - SimTime::ms(5));
  host.child.signal(SIGKILL);
  EXPECT_EQ(host.child.wait(5s), 128 + SIGKILL);
  EXPECT_EQ(loop.runUntil(SimTime::seconds(3.0)), LoopEnd::FirmwareGone);
}

TEST(HostFirmware, FreeRunningSendsCommandsOnItsOwnClockWithoutSync) {
  const std::string path = socketPath("free");
  fwif::UnixListener listener(path);
  ChildProcess child({HIL_FW_HOST, "unix://" + path, "--free-running"});
  auto link = listener.accept(10s);
  ASSERT_NE(link, nullptr) << child.stderrText();
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  int wheel = 0, step_done = 0;
  const auto until = std::chrono::steady_clock::now() + 1s;
  while (std::chrono::steady_clock::now() < until) {
    const fwif::Received r = link->receive(50ms);
    if (r.status != fwif::IoStatus::Ok) continue;
    fwif::Group g;
    fwif::GroupValues v;
    if (cat.decode(r.frame, g, v) != fwif::DecodeStatus::Ok) continue;
    wheel += g == fwif::Group::WheelCmd;
    step_done += g == fwif::Group::StepDone;
  }
  EXPECT_GT(wheel, 20);  // 200 in a second on an idle machine; a loaded one still gets some
  EXPECT_EQ(step_done, 0);
  child.signal(SIGTERM);
  EXPECT_EQ(child.wait(5s), 0) << child.stderrText();
}

TEST(HostFirmware, RefusesABadUrlWithExitStatus2AndSaysWhy) {
  ChildProcess bad_scheme({HIL_FW_HOST, "bogus://x"});
  EXPECT_EQ(bad_scheme.wait(5s), 2);
  EXPECT_NE(bad_scheme.stderrText().find("bogus"), std::string::npos) << bad_scheme.stderrText();
  ChildProcess no_bench({HIL_FW_HOST, "unix:///nonexistent/dir/x.sock?connect_timeout_ms=100"});
  EXPECT_EQ(no_bench.wait(5s), 2);
  EXPECT_NE(no_bench.stderrText().find("/nonexistent/dir/x.sock"), std::string::npos) << no_bench.stderrText();
}

}  // namespace
}  // namespace hil::bench
