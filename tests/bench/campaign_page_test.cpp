// The campaign page explains itself: every run not masked with why, fault sets in numeric
// order, and only files inside its own folder for what it shows.
#include "bench/campaign_page.hpp"

#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "common/text_file.hpp"
#include "tests/scratch_dir.hpp"

namespace hil::bench {
namespace {

RunRecord runOf(const std::string& fault_set, Verdict v, double t_s, const std::filesystem::path& dir) {
  RunRecord r;
  r.scenario = "smoke";
  r.fault_set = fault_set;
  r.fault_kind = fault_set == "none" ? "none" : "gnss.dropout";
  r.id = "smoke/" + fault_set + "/seed1";
  r.seed = 1;
  r.summary = {v, v == Verdict::Fail ? std::vector<std::string>{"mission"} : std::vector<std::string>{},
               {{"mission.t_s", t_s}, {"mission.cleared", 3}}};
  r.reason = v == Verdict::Fail ? "failed: mission" : "all 13 checks passed";
  r.report_dir = (dir / fault_set).string();
  return r;
}

TEST(CampaignPage, OrdersFaultSetsByTheirNumbersNotAsText) {
  EXPECT_TRUE(naturalLess("gnss@30s+2s", "gnss@30s+10s"));
  EXPECT_FALSE(naturalLess("gnss@30s+10s", "gnss@30s+2s"));
  EXPECT_TRUE(naturalLess("a9", "a010"));
  EXPECT_TRUE(naturalLess("a", "a1"));
  EXPECT_FALSE(naturalLess("a1", "a1"));
  EXPECT_TRUE(naturalLess("a1b", "a1c"));
}

TEST(CampaignPage, SaysWhyEachRunIsNotMaskedAndHoldsWhatItShowsInItsOwnFolder) {
  const auto d = test_support::scratchDir("campaign_page_test", "page");
  std::vector<RunRecord> runs = {runOf("none", Verdict::Pass, 40.0, d), runOf("gnss@30s+10s", Verdict::Pass, 60.0, d),
                                 runOf("gnss@30s+2s", Verdict::Pass, 41.0, d), runOf("camera@5s+60s", Verdict::Fail, 85.0, d)};
  runs[0].outcome = "masked", runs[1].outcome = "degraded", runs[2].outcome = "masked", runs[3].outcome = "failed";
  std::filesystem::create_directories(d / "camera@5s+60s");
  writeTextFile(d / "camera@5s+60s" / "report.json",
                R"({"checks": [{"name": "mission", "status": "failed", "evidence": [{"t_s": 90.0, "what": "2 of 3 balls cleared"}]}]})");
  writeTextFile(d / "camera@5s+60s" / "trajectory.png", "not a real picture, but a file to copy");
  writeTextFile(d / "camera@5s+60s" / "frames.log", "(0.000000) b2f 100#00\n");
  writeCampaignHtml("test", runs, 0.10, d / "html");
  const std::string page = readTextFile(d / "html" / "index.html").value();
  // Why: the degraded run's metric against the golden run's, the failed run's first evidence.
  EXPECT_NE(page.find("mission.t_s 60.000 (golden 40.000)"), std::string::npos) << page;
  EXPECT_NE(page.find("failed: mission — mission: 90.000 s 2 of 3 balls cleared"), std::string::npos) << page;
  EXPECT_EQ(page.find("smoke/gnss@30s+2s/seed1"), std::string::npos) << "a masked run is listed";
  // The heat map's rows: +2s before +10s.
  EXPECT_LT(page.find("<td class=\"k\">gnss@30s+2s</td>"), page.find("<td class=\"k\">gnss@30s+10s</td>"));
  // Every picture and report it shows lies inside its folder; the frame log is linked in place.
  const std::regex ref(R"re((?:src|href)="([^"]+)")re");
  int inside = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), ref); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[1];
    EXPECT_TRUE(std::filesystem::exists(d / "html" / target)) << target;
    inside += target.rfind("runs/", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(inside, 3);  // the failed run's report.json and its picture (linked and shown)
  EXPECT_NE(page.find("../camera@5s+60s/frames.log"), std::string::npos) << page;
}

}  // namespace
}  // namespace hil::bench
