#include "bench/recheck.hpp"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "bench/truth_log.hpp"
#include "common/error.hpp"
#include "common/text_file.hpp"
#include "tests/bench/run_helpers.hpp"
#include "firmware_iface/frame_log.hpp"

namespace hil::bench {
namespace {

std::filesystem::path outDir(const std::string& name) { return run_helpers::outDir("recheck_test", name); }

using run_helpers::check;
using run_helpers::scripted;
using run_helpers::shipped;

// The same verdict, reason and, check by check, the same status, figures and evidence.
void expectSameJudgement(const RunResult& run, const RunResult& again, const std::string& what) {
  EXPECT_EQ(again.verdict, run.verdict) << what << ": " << again.reason;
  EXPECT_EQ(again.reason, run.reason) << what;
  EXPECT_EQ(again.reached, run.reached) << what;
  ASSERT_EQ(again.checks.size(), run.checks.size()) << what;
  for (std::size_t i = 0; i < run.checks.size(); ++i) {
    const CheckResult &a = run.checks[i], &b = again.checks[i];
    EXPECT_EQ(b.status, a.status) << what << ": " << a.name;
    EXPECT_EQ(b.summary, a.summary) << what << ": " << a.name;
    EXPECT_EQ(b.metrics, a.metrics) << what << ": " << a.name;
    ASSERT_EQ(b.evidence.size(), a.evidence.size()) << what << ": " << a.name;
    for (std::size_t e = 0; e < a.evidence.size(); ++e) {
      EXPECT_EQ(b.evidence[e].t, a.evidence[e].t) << what << ": " << a.name;
      EXPECT_EQ(b.evidence[e].what, a.evidence[e].what) << what << ": " << a.name;
    }
  }
  EXPECT_EQ(again.fault_windows.size(), run.fault_windows.size()) << what;
}

RunResult runTo(const Scenario& s, const std::filesystem::path& out) { return runScenario(s, {out, false}); }

RunResult recheckFrom(const Scenario& s, const std::filesystem::path& out) {
  return recheckRun(s, {out / "frames.log", out / "truth.bin"});
}

TEST(Recheck, EveryShippedScenarioJudgedAgainFromItsLogsGetsTheRunsOwnVerdictAndFigures) {
  int scenarios = 0;
  for (const auto& entry : std::filesystem::directory_iterator(HIL_SOURCE_DIR "/bench/scenarios")) {
    const Scenario s = loadScenario(entry.path().string());
    const auto out = outDir(entry.path().stem().string());
    const RunResult run = runTo(s, out);
    const RunResult again = recheckFrom(s, out);
    expectSameJudgement(run, again, entry.path().filename().string());
    EXPECT_EQ(again.trajectory.truth.size(), run.trajectory.truth.size());
    EXPECT_EQ(again.trajectory.captures.size(), run.trajectory.captures.size());
    EXPECT_EQ(again.stops, run.stops);
    ++scenarios;
  }
  EXPECT_GE(scenarios, 5);
}

TEST(Recheck, FailuresHangsAndLatchedInputsOfARunAreJudgedOfflineAsTheRunJudgedThem) {
  const std::pair<const char*, Verdict> cases[] = {
      {"--garbage", Verdict::Fail},                            // undecodable frames: protocol fails
      {"--latched --react --wake-us 20000", Verdict::Fail},    // inputs wait for its wake-ups: latency fails
      {"--hang-after 500", Verdict::Hang},                     // it stops answering
      {"--bad-datagrams", Verdict::Fail},                      // garbage on the link, in no frame log: protocol fails
  };
  for (const auto& [args, verdict] : cases) {
    const Scenario s = scripted(args);
    const auto out = outDir("scripted");
    const RunResult run = runTo(s, out);
    EXPECT_EQ(run.verdict, verdict) << args << ": " << run.reason;
    expectSameJudgement(run, recheckFrom(s, out), args);
  }
}

TEST(Recheck, ARecordedRunIsJudgedAgainWithNewBudgets) {
  Scenario s = shipped("smoke.yaml");
  const auto out = outDir("budgets");
  const RunResult run = runTo(s, out);
  ASSERT_EQ(run.verdict, Verdict::Pass) << run.reason;
  const double max_ms = check(run, "latency").metrics.at("max_ms");
  ASSERT_GT(max_ms, 0.0);
  s.checks.get<LatencyCheckDef>().max = SimTime::us(static_cast<std::int64_t>(max_ms * 1e3) / 2);  // half what it measured
  const RunResult tighter = recheckFrom(s, out);
  EXPECT_EQ(tighter.verdict, Verdict::Fail) << tighter.reason;
  EXPECT_EQ(tighter.reason, "failed: latency");
  EXPECT_TRUE(check(tighter, "latency").failed());
  EXPECT_EQ(check(tighter, "latency").metrics, check(run, "latency").metrics);  // the same measurement, judged anew
}

TEST(Recheck, WithoutTruthTheFrameChecksJudgeAsInTheRunAndTheOthersSayNotJudged) {
  const Scenario s = shipped("smoke.yaml");
  const auto out = outDir("no_truth");
  const RunResult run = runTo(s, out);
  const RunResult again = recheckRun(s, {out / "frames.log", {}});
  EXPECT_EQ(again.verdict, Verdict::Pass) << again.reason;
  int judged = 0;
  for (const CheckResult& c : again.checks) {
    const bool frames_only = c.name == "commands" || c.name == "cycles" || c.name == "latency" || c.name == "loop_time" ||
                             c.name == "protocol";
    if (!frames_only) {
      EXPECT_EQ(c.status, CheckStatus::NotJudged) << c.name;
      EXPECT_NE(c.summary.find("not judged: no truth"), std::string::npos) << c.summary;
      EXPECT_NE(again.reason.find(c.name), std::string::npos) << again.reason;
      continue;
    }
    ++judged;
    EXPECT_EQ(c.status, check(run, c.name).status) << c.name;
    if (c.name != "protocol") {  // protocol counts stops, and frames alone have more of them
      EXPECT_EQ(c.metrics, check(run, c.name).metrics) << c.name;
    }
  }
  EXPECT_EQ(judged, 5);
  EXPECT_NE(again.reason.find("all 5 judged checks passed; not judged: serve"), std::string::npos) << again.reason;
  EXPECT_NE(again.rechecked.find("(no truth)"), std::string::npos);
}

// The run's frames.log as a lab's `candump -l` would have it: one bus, epoch times.
void asCapture(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::ofstream out(to);
  for (const fwif::LoggedFrame& f : fwif::readCandumpLog(from)) {
    const std::int64_t us = f.time.count() + 1'766'400'000'000'000;  // 2025-12-22 UTC
    char stamp[40];
    std::snprintf(stamp, sizeof stamp, "(%lld.%06lld) can0 ", static_cast<long long>(us / 1'000'000),
                  static_cast<long long>(us % 1'000'000));
    out << stamp << fwif::toCandump(f.frame) << "\n";
  }
}

TEST(Recheck, ACandumpCaptureOfOneBusIsSplitByTheCatalogueAndTimedFromItsFirstFrame) {
  const Scenario s = shipped("smoke.yaml");
  const auto out = outDir("capture");
  runTo(s, out);
  const RunResult ours = recheckRun(s, {out / "frames.log", {}});
  asCapture(out / "frames.log", out / "can0.log");
  const RunResult capture = recheckRun(s, {out / "can0.log", {}});
  EXPECT_NE(capture.rechecked.find("a capture: directions from the catalogue"), std::string::npos) << capture.rechecked;
  EXPECT_EQ(capture.verdict, ours.verdict) << capture.reason;
  for (const char* name : {"commands", "cycles", "latency", "loop_time"}) {
    EXPECT_EQ(check(capture, name).status, check(ours, name).status) << name;
    EXPECT_EQ(check(capture, name).metrics, check(ours, name).metrics) << name;
  }
  EXPECT_EQ(check(capture, "protocol").metrics.at("bad_frames"), 0.0);  // no bench frame taken for the firmware's
}

TEST(Recheck, ATruthLogThatIsCutShortOrNotOneNamesTheFileAndTheByte) {
  Scenario s = shipped("smoke.yaml");
  s.duration = SimTime::s(20);  // a short run; below, a whole smoke.yaml is the longer one
  const auto out = outDir("bad_truth");
  runTo(s, out);
  const std::string bytes = readTextFile(out / "truth.bin").value();
  const auto expectError = [&](const std::string& content, const std::string& message) {
    std::ofstream(out / "bad.bin", std::ios::binary) << content;
    try {
      recheckRun(s, {out / "frames.log", out / "bad.bin"});
      ADD_FAILURE() << "no error for " << message;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  expectError(bytes.substr(0, bytes.size() / 2), "bad.bin: byte ");
  expectError(bytes.substr(0, bytes.size() - 3), "bad.bin: byte ");
  expectError(std::string("HILTRUTH\x07\0\0\0", 12), "truth log version 7");
  expectError("not a truth log at all", "bad.bin: not a truth log");
  std::string wrong_tag = bytes;
  wrong_tag[12] = 'X';  // the first record's tag
  expectError(wrong_tag, "bad.bin: byte 13: unknown record tag");
  // Another run's truth: the frames of the longer run outlast its stops.
  const Scenario longer = shipped("smoke.yaml");
  const auto other = outDir("bad_truth_other");
  runTo(longer, other);
  try {
    recheckRun(longer, {other / "frames.log", out / "truth.bin"});
    ADD_FAILURE() << "no error for another run's truth";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("are the two logs of one run?"), std::string::npos) << e.what();
  }
}

TEST(Recheck, TheTruthLogHoldsEveryStopAndRepeatsOnlyWhatChanged) {
  const Scenario s = shipped("smoke.yaml");
  const auto out = outDir("truth_size");
  const RunResult run = runTo(s, out);
  TruthLogReader reader(out / "truth.bin");
  std::uint64_t stops = 0;
  RecordedStop stop;
  for (; reader.next(stop); ++stops) {
  }
  EXPECT_EQ(stops, run.stops);
  EXPECT_EQ(reader.end().reached, run.reached);
  EXPECT_EQ(reader.end().verdict, Verdict::Pass);
  EXPECT_EQ(stop.truth.floor.size(), 0u);  // smoke clears its field
  // The floor's three balls (40 bytes each) are not repeated at each of 18000 stops.
  EXPECT_LT(std::filesystem::file_size(out / "truth.bin"), run.stops * 240);
}

}  // namespace
}  // namespace hil::bench
