// Real time's bookkeeping: the bench's late spans answer "was the bench late here?" for the
// interval asked and no other; a timing check blames the firmware only where the bench kept
// its budget; an inconclusive check reads back as not failed, shows as JUnit's skipped, and
// an inconclusive run exits 4. (The runs themselves: tests/bench/realtime/check_realtime.sh.)
#include <gtest/gtest.h>

#include "bench/checks/cycle_check.hpp"
#include "bench/checks/latency_check.hpp"
#include "bench/realtime_pacer.hpp"
#include "bench/report.hpp"
#include "bench/run_report.hpp"
#include "check_feed.hpp"

namespace hil::bench {
namespace {

using test_feed::Feed;
using test_feed::mentions;

constexpr SimTime kBudget = SimTime::us(500), kStep = SimTime::ms(1);

// On time to 5 s, then 3, 2 and 1 ms late at 5.000, 5.001 and 5.002 s, then on time again.
BenchLateness aStall() {
  BenchLateness l;
  for (SimTime t = SimTime::s(4); t < SimTime::s(6); t += kStep) {
    const std::int64_t k = (t - SimTime::s(5)).count() / 1000;
    l.record(t, k >= 0 && k < 3 ? SimTime::ms(3 - k) : SimTime::us(40), kBudget, kStep);
  }
  return l;
}

TEST(BenchLateness, NamesTheSpanWhereTheBenchWasLateAndNoOtherInterval) {
  const BenchLateness l = aStall();
  ASSERT_EQ(l.spans().size(), 1u);
  EXPECT_EQ(l.spans()[0].from, SimTime::s(5));
  EXPECT_EQ(l.spans()[0].worst, SimTime::ms(3));
  // It caught up at 5.003 s (each step out 3 ms after 5.000 s), and frames queued meanwhile are read within a step.
  EXPECT_EQ(l.spans()[0].to, SimTime::seconds(5.004));
  EXPECT_FALSE(l.during(SimTime::seconds(4.9), SimTime::seconds(4.999)));
  EXPECT_FALSE(l.during(SimTime::seconds(5.004), SimTime::seconds(5.1)));
  const auto why = l.during(SimTime::seconds(4.995), SimTime::seconds(5.0005));
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("3.000 ms late"), std::string::npos) << *why;
  EXPECT_TRUE(l.during(SimTime::seconds(5.0035), SimTime::seconds(5.01)));  // a frame read just after the catch-up
}

TEST(BenchLateness, StepsWithinTheBudgetOpenNoSpan) {
  BenchLateness l;
  for (SimTime t; t < SimTime::s(1); t += kStep) l.record(t, kBudget, kBudget, kStep);
  EXPECT_TRUE(l.spans().empty());
  EXPECT_FALSE(l.during(SimTime::zero(), SimTime::s(1)));
}

// A firmware on time up to 5 s (every periodic message), then a WHEEL_CMD 15 ms after the last.
CheckResult cyclesWithALateCommand(const BenchLateness* bench) {
  Feed f;
  f.bench = bench;
  auto check = makeCheck(CycleCheckDef{}, f.context());
  f.healthy(*check, SimTime::seconds(5.001));
  for (SimTime t = SimTime::seconds(5.001); t <= SimTime::seconds(5.015); t += kStep) {
    if (t == SimTime::seconds(5.015)) f.add(fwif::Group::WheelCmd, {20.0, 20.0, 0.0});
    f.at(*check, t);
  }
  return check->finish(SimTime::seconds(5.015), false);
}

TEST(CycleCheck, AnIntervalMeasuredWhileTheBenchWasLateIsInconclusiveAndOtherwiseFails) {
  const BenchLateness late = aStall();
  const CheckResult excused = cyclesWithALateCommand(&late);
  EXPECT_EQ(excused.status, CheckStatus::Inconclusive);
  EXPECT_TRUE(mentions(excused, "not judged: the bench was 3.000 ms late")) << excused.evidence.at(0).what;
  const CheckResult blamed = cyclesWithALateCommand(nullptr);  // lockstep, or a bench that kept its budget
  EXPECT_EQ(blamed.status, CheckStatus::Failed);
  EXPECT_TRUE(mentions(blamed, "WHEEL_CMD interval 15.000 ms"));
}

TEST(LatencyCheck, ACommandArrivingBeforeTheFramesOfItsStopAnswersOnlyTheEarlierOnes) {
  // Real time: the command arrived at 2.0004 s, before the frames sent at the 2.001 s deadline.
  Feed f;
  auto check = makeCheck(LatencyCheckDef{}, f.context());
  f.sensor_frames = {{SimTime::s(2), {}}};
  f.add(fwif::Group::WheelCmd, {20.0, 20.0, 0.0});
  f.decoded.back().at = SimTime::seconds(2.0004);
  check->observe({SimTime::seconds(2.001), f.truth, {}, f.decoded, f.sensor_frames, {}, {}, f.state});
  const CheckResult r = check->finish(SimTime::seconds(2.002), false);
  EXPECT_TRUE(r.passed());
  EXPECT_NEAR(r.metrics.at("max_ms"), 0.4, 1e-9);
}

TEST(Verdict, AnInconclusiveRunExitsFourAndItsCheckIsJunitsSkippedNotAFailure) {
  EXPECT_EQ(exitStatus(Verdict::Inconclusive), 4);
  EXPECT_EQ(verdictNamed("inconclusive"), Verdict::Inconclusive);
  Scenario s;
  s.name = "rt";
  RunResult r;
  r.verdict = Verdict::Inconclusive;
  CheckResult cycles;
  cycles.name = "cycles";
  inconclusive(cycles, SimTime::s(5), "WHEEL_CMD interval 15.000 ms", "the bench was 3.000 ms late");
  r.checks = {cycles};
  const std::string x = junitXml(s, r);
  EXPECT_NE(x.find("failures=\"0\" errors=\"0\" skipped=\"1\""), std::string::npos) << x;
  EXPECT_NE(x.find("<skipped message=\"inconclusive: the bench was late"), std::string::npos) << x;
  EXPECT_EQ(x.find("<failure"), std::string::npos) << x;
  const ReportedRun back = parseReport(reportJson(s, r), "report.json");
  EXPECT_TRUE(back.summary.failed_checks.empty());
  EXPECT_EQ(back.summary.verdict, Verdict::Inconclusive);
}

TEST(CheckStatus, AFailureAfterAnInconclusiveMomentStillFails) {
  CheckResult c;
  inconclusive(c, SimTime::s(1), "interval 9 ms", "the bench was 4 ms late");
  fail(c, SimTime::s(2), "interval 12 ms");
  EXPECT_EQ(c.status, CheckStatus::Failed);
  inconclusive(c, SimTime::s(3), "interval 9 ms", "the bench was 4 ms late");
  EXPECT_EQ(c.status, CheckStatus::Failed);
  // With the evidence full of inconclusive moments, a failure still shows why it failed.
  for (int i = 0; i < 20; ++i) inconclusive(c, SimTime::s(4), "interval 9 ms", "the bench was 4 ms late");
  fail(c, SimTime::s(5), "interval 14 ms");
  EXPECT_EQ(c.evidence.size(), kMaxEvidence);
  EXPECT_TRUE(mentions(c, "interval 14 ms"));
}

}  // namespace
}  // namespace hil::bench
