// A hostile firmware (issue 17): for each way the scripted firmware can misbehave, the run ends
// within its timeout with the right verdict and the evidence in its reason or checks; the report
// and the frame log up to that point are whole and valid; and no process the firmware started
// outlives the run. The test process is a child subreaper, so a firmware's orphans become its
// children and can be counted.
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "bench/firmware_process.hpp"
#include "bench/report.hpp"
#include "bench/run_report.hpp"
#include "bench/truth_log.hpp"
#include "firmware_iface/frame_log.hpp"
#include "run_helpers.hpp"

namespace hil::bench {
namespace {

using namespace std::chrono_literals;
using run_helpers::check;
using run_helpers::outDir;
using run_helpers::scripted;

// The processes whose parent is this one and that are not zombies, after reaping every zombie
// child and giving a killed one up to `grace` to die.
std::vector<int> livingChildren(std::chrono::milliseconds grace = 2000ms) {
  std::vector<int> alive;
  const auto deadline = std::chrono::steady_clock::now() + grace;
  do {
    while (::waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    alive.clear();
    for (const ChildEntry& c : childrenOfThisProcess())
      if (c.state != 'Z') alive.push_back(c.pid);
    if (alive.empty()) return alive;
    std::this_thread::sleep_for(20ms);
  } while (std::chrono::steady_clock::now() < deadline);
  return alive;
}

struct Hostile : ::testing::Test {
  void SetUp() override { ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0); }

  // Runs smoke.yaml (5 s, 300 ms lockstep timeout) against the scripted firmware with `args`,
  // writing its files; checks what every hostile run must leave behind.
  RunResult run(const std::string& name, const std::string& args) {
    dir = outDir("hostile", name);
    const auto start = std::chrono::steady_clock::now();
    const Scenario scenario = scripted(args);
    RunResult r = runScenario(scenario, {dir, false});
    wall = std::chrono::steady_clock::now() - start;
    writeReports(scenario, r, dir);  // as `hilbench run --out` does
    EXPECT_LT(wall, 20s) << "the run did not end within its timeouts";
    const ReportedRun rep = readReport(dir / "report.json");  // throws on a report that is not whole
    EXPECT_EQ(rep.summary.verdict, r.verdict);
    EXPECT_EQ(rep.reason, r.reason);
    frames = fwif::readCandumpLog(dir / "frames.log");
    TruthLogReader truth(dir / "truth.bin");
    RecordedStop stop;
    while (truth.next(stop)) ++stops;
    EXPECT_EQ(livingChildren(), std::vector<int>{}) << "processes outlived the run";
    return r;
  }

  std::filesystem::path dir;
  std::chrono::steady_clock::duration wall{};
  std::vector<fwif::LoggedFrame> frames;
  int stops = 0;
};

TEST_F(Hostile, AFirmwareThatSegfaultsEndsAsACrashNamingTheSignal) {
  const RunResult r = run("segfault", "--segfault-after 200");
  EXPECT_EQ(r.verdict, Verdict::Crash) << r.reason;
  EXPECT_NE(r.reason.find("was killed by signal 11 (Segmentation fault)"), std::string::npos) << r.reason;
  EXPECT_GT(stops, 150);
}

TEST_F(Hostile, AFirmwareThatAbortsEndsAsACrashNamingTheSignal) {
  const RunResult r = run("abort", "--abort-after 200");
  EXPECT_EQ(r.verdict, Verdict::Crash) << r.reason;
  EXPECT_NE(r.reason.find("was killed by signal 6 (Aborted)"), std::string::npos) << r.reason;
}

TEST_F(Hostile, AFirmwareThatFloodsTheLinkWithoutAnsweringEndsAsAHang) {
  const RunResult r = run("flood", "--flood-after 200");
  EXPECT_EQ(r.verdict, Verdict::Hang) << r.reason;
  EXPECT_LT(r.reached, SimTime::s(2));
  EXPECT_GT(frames.size(), 1000u);  // the flood is in the log, up to where the bench stopped reading
}

TEST_F(Hostile, AFirmwareAnsweringTheStepBeforeEndsAsAHangNamingTheTimeItAnswered) {
  const RunResult r = run("stale", "--stale-after 200");
  EXPECT_EQ(r.verdict, Verdict::Hang) << r.reason;
  EXPECT_NE(r.reason.find("STEP_DONE for other times"), std::string::npos) << r.reason;
}

TEST_F(Hostile, AFirmwareThatFallsSilentButAnswersFailsTheCycleCheckOnItsWheelCommand) {
  const RunResult r = run("quiet", "--quiet-after 400");
  EXPECT_EQ(r.verdict, Verdict::Fail) << r.reason;
  const CheckResult& c = check(r, "cycles");
  EXPECT_TRUE(c.failed()) << c.summary;
  EXPECT_NE(c.summary.find("WHEEL_CMD"), std::string::npos) << c.summary;
  EXPECT_GE(r.reached, SimTime::seconds(4.99));
}

TEST_F(Hostile, WheelCommandsAtTheSignalsExtremesFailTheCommandCheck) {
  const RunResult r = run("wheels_max", "--wheels-max");
  EXPECT_EQ(r.verdict, Verdict::Fail) << r.reason;
  EXPECT_TRUE(check(r, "commands").failed()) << check(r, "commands").summary;
}

TEST_F(Hostile, WheelCommandsOfEveryWrongLengthAreCountedByTheProtocolCheck) {
  const RunResult r = run("lengths", "--every-wrong-length");
  const CheckResult& p = check(r, "protocol");
  EXPECT_TRUE(p.failed()) << p.summary;
  EXPECT_GT(p.metrics.at("bad_frames"), 8.0 * 900) << p.summary;  // 8 a step
  EXPECT_TRUE(check(r, "commands").passed()) << check(r, "commands").summary;  // the right ones still count
}

TEST_F(Hostile, AFirmwareThatClosesAndReopensItsLinkEndsAsACrash) {
  const RunResult r = run("reconnect", "--reconnect-after 200");
  EXPECT_EQ(r.verdict, Verdict::Crash) << r.reason;
  EXPECT_NE(r.reason.find("went away"), std::string::npos) << r.reason;
}

TEST_F(Hostile, AFirmwareWhoseChildHoldsTheLinkOpenStillEndsAndTheChildIsGone) {
  const RunResult r = run("fork_holder", "--fork-holder --exit-after 200");
  EXPECT_TRUE(r.verdict == Verdict::Crash || r.verdict == Verdict::Hang) << r.reason;
  EXPECT_LT(wall, 5s);
}

TEST_F(Hostile, AChildThatLeftTheFirmwaresProcessGroupIsGoneWithTheRunToo) {
  const RunResult r = run("fork_escapee", "--fork-escapee --exit-after 200");
  EXPECT_TRUE(r.verdict == Verdict::Crash || r.verdict == Verdict::Hang) << r.reason;
}

TEST_F(Hostile, AFirmwareThatIgnoresSigtermIsKilledAfterItsGrace) {
  const RunResult r = run("ignore_sigterm", "--ignore-sigterm");
  EXPECT_EQ(r.verdict, Verdict::Fail) << r.reason;  // it never reports state, pose or loop timing
  EXPECT_GE(r.reached, SimTime::seconds(4.99));
}

TEST_F(Hostile, AFirmwarePrintingInALoopHasItsOutputCappedAndTheRunGoesOn) {
  const RunResult r = run("chatter", "--chatter");
  EXPECT_EQ(r.verdict, Verdict::Fail) << r.reason;  // as without the chatter: it never reports state
  EXPECT_GE(r.reached, SimTime::seconds(4.99));
  const auto size = std::filesystem::file_size(dir / "firmware.stderr.log");
  EXPECT_LE(size, kFirmwareOutputLimit);
  EXPECT_GT(size, kFirmwareOutputLimit / 2);
}

}  // namespace
}  // namespace hil::bench
