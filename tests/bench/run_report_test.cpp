// report.json is written and read by one schema: what a run writes reads back as the same
// typed values, and a report the campaign cannot trust is an error naming the file and field.
#include "bench/run_report.hpp"

#include <gtest/gtest.h>

namespace hil::bench {
namespace {

RunResult aRun() {
  RunResult r;
  r.verdict = Verdict::Fail;
  r.reason = "failed: serve";
  r.reached = SimTime::s(120);
  r.firmware = "hil_fw_host over unix:///tmp/x.sock";
  r.firmware_hash = 0x1234;
  CheckResult mission;
  mission.name = "mission";
  mission.metrics = {{"t_s", 98.5}, {"cleared", 16}, {"speed_rate", 0.8}};
  CheckResult serve;
  serve.name = "serve";
  serve.status = CheckStatus::Failed;
  serve.metrics = {{"serves", 3}};
  r.checks = {mission, serve};
  return r;
}

std::string without(std::string text, const std::string& cut) {
  const auto at = text.find(cut);
  if (at != std::string::npos) text.erase(at, cut.size());
  return text;
}

TEST(RunReport, WhatARunWritesReadsBackAsTheSameTypedValues) {
  Scenario s;
  s.name = "smoke";
  const ReportedRun back = parseReport(reportJson(s, aRun()), "report.json");
  EXPECT_EQ(back.summary.verdict, Verdict::Fail);
  EXPECT_EQ(back.summary.failed_checks, std::vector<std::string>{"serve"});
  EXPECT_EQ(back.summary.metrics.at("mission.t_s"), 98.5);
  EXPECT_EQ(back.summary.metrics.at("serve.serves"), 3.0);
  EXPECT_EQ(back.reason, "failed: serve");
  EXPECT_EQ(back.firmware, "hil_fw_host over unix:///tmp/x.sock");
  EXPECT_EQ(back.firmware_hash, "0000000000001234");
  EXPECT_EQ(back.sim_s, 120.0);
}

TEST(RunReport, ACheckThatRanWithoutAMetricCampaignsCompareIsAnError) {
  RunResult r = aRun();
  r.checks[0].metrics.erase("t_s");  // e.g. renamed to "time_s" in the check
  try {
    parseReport(reportJson(Scenario{}, r), "runs/x/report.json");
    FAIL() << "expected a ReportError";
  } catch (const ReportError& e) {
    EXPECT_NE(std::string(e.what()).find("runs/x/report.json: check 'mission' ran without its metric 't_s'"), std::string::npos)
        << e.what();
  }
  RunResult no_mission = aRun();
  no_mission.checks.erase(no_mission.checks.begin());  // mission disabled: nothing to compare, no error
  EXPECT_EQ(parseReport(reportJson(Scenario{}, no_mission), "r").summary.metrics.count("mission.t_s"), 0u);
}

TEST(RunReport, AnotherSchemaAnUnknownVerdictOrAMissingFieldIsAnErrorNamingIt) {
  const std::string good = reportJson(Scenario{}, aRun());
  const auto message = [](const std::string& text) {
    try {
      parseReport(text, "r.json");
    } catch (const ReportError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{").find("r.json: not JSON"), std::string::npos);
  EXPECT_EQ(message(without(good, "\"reason\": \"failed: serve\",")), "r.json: reason: missing");
  std::string other = good;
  other.replace(other.find("hilbench.report/1"), 17, "hilbench.report/2");
  EXPECT_EQ(message(other), "r.json: schema: expected hilbench.report/1");
  std::string verdict = good;
  verdict.replace(verdict.find("\"fail\""), 6, "\"meh\"");
  EXPECT_EQ(message(verdict), "r.json: verdict: unknown verdict 'meh'");
  std::string passed = good;
  passed.replace(passed.find("\"passed\": true"), 14, "\"passed\": 1");
  EXPECT_EQ(message(passed), "r.json: checks[0].passed: expected true or false");
}

}  // namespace
}  // namespace hil::bench
