// The campaign executor end to end, with the real hilbench as its workers: outcomes against
// golden runs, resume after SIGKILL, shards that merge into the unsharded result, determinism,
// the regression gate.
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "bench/campaign_db.hpp"
#include "bench/campaign_report.hpp"
#include "bench/firmware_process.hpp"
#include "common/error.hpp"
#include "tests/scratch_dir.hpp"

namespace hil::bench {
namespace {

using namespace std::chrono_literals;

// smoke_campaign.yaml on a 45 s smoke.yaml: 8 runs, each half as long (tests/bench/short_campaign.yaml).
const std::string kCampaign = HIL_SOURCE_DIR "/tests/bench/short_campaign.yaml";

std::filesystem::path fresh(const std::string& name) { return test_support::scratchDir("campaign_test", name); }

int hilbench(std::vector<std::string> args) {
  args.insert(args.begin(), HILBENCH);
  ChildProcess p(args);
  const int rc = p.wait(120s);
  EXPECT_GE(rc, 0) << "hilbench did not finish";
  return rc;
}

// (id, outcome, verdict, failed checks) for every run: what must not change between runs.
std::vector<std::string> table(const std::filesystem::path& db) {
  std::vector<std::string> t;
  for (const RunRecord& r : CampaignDb(db).all()) {
    std::string checks;
    for (const auto& c : r.summary.failed_checks) checks += c + ",";
    t.push_back(r.id + " " + r.outcome + " " + std::string(toString(r.summary.verdict)) + " " + checks);
  }
  return t;
}

TEST(CampaignRun, RecordsEveryRunWithItsOutcomeAgainstTheGoldenRun) {
  const auto d = fresh("whole");
  ASSERT_EQ(hilbench({"campaign", kCampaign, "--out", d.string(), "--jobs", "2", "--quiet"}), 0);
  const auto runs = CampaignDb(d / "campaign.db").all();
  ASSERT_EQ(runs.size(), 8u);
  for (const RunRecord& r : runs) {
    EXPECT_FALSE(r.outcome.empty()) << r.id;
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(r.report_dir) / "report.json")) << r.id;
    if (r.fault_set == "none") {
      EXPECT_EQ(r.outcome, "masked") << r.id << ": " << r.reason;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(d / "junit.xml"));
  // The same campaign again, from scratch: the same outcome table.
  const auto e = fresh("again");
  ASSERT_EQ(hilbench({"campaign", kCampaign, "--out", e.string(), "--jobs", "1", "--quiet"}), 0);
  EXPECT_EQ(table(d / "campaign.db"), table(e / "campaign.db"));
  // And comparing a campaign with itself finds no regression; a worse copy does.
  EXPECT_EQ(hilbench({"compare", (d / "campaign.db").string(), (e / "campaign.db").string()}), 0);
  {
    CampaignDb worse(e / "campaign.db");
    RunRecord r = worse.all().front();
    r.summary.verdict = Verdict::Hang;
    worse.insert(r);
    worse.classifyAll(0.10);
  }
  EXPECT_EQ(hilbench({"compare", (d / "campaign.db").string(), (e / "campaign.db").string()}), 1);
  // Against a database with no run in common (here: none at all) the gate refuses, not passes.
  const auto empty = fresh("empty");
  { CampaignDb none(empty / "campaign.db"); }
  EXPECT_EQ(hilbench({"compare", (d / "campaign.db").string(), (empty / "campaign.db").string()}), 2);
  // A report that cannot be written is an error, not a silent exit 0.
  EXPECT_EQ(hilbench({"report", (d / "campaign.db").string(), "--junit", (empty / "no_such_dir" / "junit.xml").string()}), 2);
  const auto html = fresh("html");
  ASSERT_EQ(hilbench({"report", (d / "campaign.db").string(), "--html", html.string()}), 0);
  EXPECT_TRUE(std::filesystem::file_size(html / "index.html") > 500);
}

TEST(CampaignRun, ResumesAfterBeingKilledAndRecordsEveryRunExactlyOnce) {
  const auto d = fresh("resume");
  const auto db = d / "campaign.db";
  {
    ChildProcess c({HILBENCH, "campaign", kCampaign, "--out", d.string(), "--jobs", "1", "--quiet"});
    for (int i = 0; i < 600; ++i) {  // until three runs are in (at most 60 s)
      std::this_thread::sleep_for(100ms);
      if (std::filesystem::exists(db) && CampaignDb(db).finishedIds().size() >= 3) break;
    }
    c.signal(SIGKILL);
    EXPECT_EQ(c.wait(10s), 128 + SIGKILL);
  }
  const std::size_t before = CampaignDb(db).finishedIds().size();
  EXPECT_GE(before, 3u);
  EXPECT_LT(before, 8u);
  ASSERT_EQ(hilbench({"campaign", kCampaign, "--out", d.string(), "--jobs", "2", "--quiet"}), 0);
  const auto runs = CampaignDb(db).all();
  ASSERT_EQ(runs.size(), 8u);
  for (const RunRecord& r : runs) EXPECT_NE(r.summary.verdict, Verdict::Error) << r.id << ": " << r.reason;  // resumed, not broken
  const auto whole = fresh("resume_ref");
  ASSERT_EQ(hilbench({"campaign", kCampaign, "--out", whole.string(), "--quiet"}), 0);
  EXPECT_EQ(table(db), table(whole / "campaign.db"));
}

// Killed at moments spread over its work — starting workers, waiting for them, writing a run to
// the database, writing reports — and resumed each time: in the end every run is recorded once,
// with the figures of a campaign that was never killed.
TEST(CampaignRun, KilledAgainAndAgainAtAnyMomentItStillRecordsEveryRunExactlyOnce) {
  const auto d = fresh("kill_often");
  const auto db = d / "campaign.db";
  int kills = 0;
  for (int delay_ms = 100; delay_ms <= 1500; delay_ms += 70) {
    ChildProcess c({HILBENCH, "campaign", kCampaign, "--out", d.string(), "--jobs", "2", "--quiet"});
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    c.signal(SIGKILL);
    if (c.wait(10s) == 128 + SIGKILL) ++kills;
    if (std::filesystem::exists(db) && CampaignDb(db).finishedIds().size() == 8) break;
  }
  EXPECT_GE(kills, 3);
  ASSERT_EQ(hilbench({"campaign", kCampaign, "--out", d.string(), "--jobs", "2", "--quiet"}), 0);
  const auto runs = CampaignDb(db).all();
  ASSERT_EQ(runs.size(), 8u);
  const auto whole = fresh("kill_often_ref");
  ASSERT_EQ(hilbench({"campaign", kCampaign, "--out", whole.string(), "--quiet"}), 0);
  EXPECT_EQ(table(db), table(whole / "campaign.db"));
}

TEST(CampaignRun, ASecondCampaignOnTheSameFolderIsRefusedWhileTheFirstRuns) {
  const auto d = fresh("locked");
  ChildProcess first({HILBENCH, "campaign", kCampaign, "--out", d.string(), "--jobs", "1", "--quiet"});
  for (int i = 0; i < 600 && !std::filesystem::exists(d / "campaign.db"); ++i) std::this_thread::sleep_for(100ms);
  EXPECT_EQ(hilbench({"campaign", kCampaign, "--out", d.string(), "--quiet"}), 2);
  first.signal(SIGKILL);
  first.wait(10s);
  // Its lock went with it: the campaign resumes there.
  EXPECT_EQ(hilbench({"campaign", kCampaign, "--out", d.string(), "--jobs", "2", "--quiet"}), 0);
}

TEST(CampaignRun, ShardsMergedEqualTheUnshardedCampaign) {
  const auto d = fresh("shards");
  for (const char* k : {"1/3", "2/3", "3/3"})
    ASSERT_EQ(hilbench({"campaign", kCampaign, "--out", d.string(), "--db", (d / (std::string("s") + k[0] + ".db")).string(),
                        "--shard", k, "--quiet"}),
              0);
  ASSERT_EQ(hilbench({"merge", (d / "all.db").string(), (d / "s1.db").string(), (d / "s2.db").string(), (d / "s3.db").string()}), 0);
  const auto whole = fresh("unsharded");
  ASSERT_EQ(hilbench({"campaign", kCampaign, "--out", whole.string(), "--quiet"}), 0);
  EXPECT_EQ(table(d / "all.db"), table(whole / "campaign.db"));
}

// `hilbench merge` SIGKILLed at moments spread over its work leaves OUT.db with all the shards'
// runs or none of them — never a part that `report` and `compare` would take for the whole
// campaign. A kill that leaves SQLite's journal behind came inside the merge's transaction.
TEST(CampaignMerge, KilledAtAnyMomentItLeavesTheOutputWholeOrAsItWas) {
  const auto d = fresh("merge_kill");
  std::vector<std::string> merge_args{HILBENCH, "merge", (d / "all.db").string()};
  constexpr int kShards = 3, kRunsPerShard = 1000;  // a merge of about 100 ms
  for (int k = 0; k < kShards; ++k) {
    const auto shard = d / ("s" + std::to_string(k) + ".db");
    CampaignDb db(shard);
    db.transaction([&] {
      for (int i = 0; i < kRunsPerShard; ++i) {
        RunRecord r;
        r.id = "s/f" + std::to_string(k) + "/seed" + std::to_string(i);
        r.scenario = "s";
        r.fault_set = i % 5 == 0 ? "none" : "f" + std::to_string(k);
        r.seed = static_cast<std::uint64_t>(i);
        r.summary.metrics = {{"mission.t_s", 100.0 + i % 7}, {"mission.cleared", 16}};
        r.reason = std::string(100, 'x');
        db.insert(r);
      }
    });
    merge_args.push_back(shard.string());
  }
  const std::size_t whole = kShards * kRunsPerShard;
  int kills = 0, inside = 0;
  for (int delay_ms = 2; delay_ms <= 300; delay_ms += 10) {
    std::filesystem::remove(d / "all.db");
    ChildProcess c(merge_args);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    c.signal(SIGKILL);
    if (c.wait(10s) != 128 + SIGKILL) break;  // it finished first: later delays would too
    ++kills;
    inside += std::filesystem::exists(d / "all.db-journal") ? 1 : 0;
    if (!std::filesystem::exists(d / "all.db")) continue;
    const std::size_t n = CampaignDb(d / "all.db").all().size();  // opening rolls a journal back
    EXPECT_TRUE(n == 0 || n == whole) << "killed after " << delay_ms << " ms: " << n << " of " << whole << " runs";
  }
  std::printf("%d kills, %d of them inside the merge's transaction\n", kills, inside);
  EXPECT_GE(inside, 1) << kills << " kills, none inside the merge's transaction: the test judged nothing";
  ASSERT_EQ(hilbench({"merge", (d / "all.db").string(), (d / "s0.db").string(), (d / "s1.db").string(), (d / "s2.db").string()}), 0);
  EXPECT_EQ(CampaignDb(d / "all.db").all().size(), whole);
}

TEST(CampaignDatabase, ADamagedFileIsReportedNeverReadAsAShorterOne) {
  const auto d = fresh("corrupt");
  const auto db = d / "campaign.db";
  {
    CampaignDb c(db);
    for (int i = 0; i < 400; ++i) {
      RunRecord r;
      r.id = "s/f/seed" + std::to_string(i);
      r.reason = std::string(200, 'x');  // enough rows for several pages
      c.insert(r);
    }
  }
  ASSERT_EQ(CampaignDb(db).all().size(), 400u);
  {  // garbage over a page in the middle of the file, as a bad disk or a careless copy leaves it
    std::fstream f(db, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(std::filesystem::file_size(db) / 2));
    const std::string junk(4096, '\x5A');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  try {
    CampaignDb damaged(db);
    damaged.all();
    ADD_FAILURE() << "a damaged database was read";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(db.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(hilbench({"report", db.string()}), 2);  // not an empty table and exit 0
  std::ofstream(d / "text.db") << "not a database at all, just text that is long enough to be a header of one...";
  EXPECT_EQ(hilbench({"report", (d / "text.db").string()}), 2);
}

TEST(Outcomes, FollowTheChecksAndTheGoldenRun) {
  RunSummary golden{Verdict::Pass, {}, {{"mission.t_s", 100.0}, {"mission.cleared", 16}, {"estimator.mean_m", 0.15}}};
  RunSummary same = golden;
  same.metrics["mission.t_s"] = 105.0;
  EXPECT_EQ(classify(same, &golden, 0.10), Outcome::Masked);
  RunSummary slow = golden;
  slow.metrics["mission.t_s"] = 130.0;
  EXPECT_EQ(classify(slow, &golden, 0.10), Outcome::Degraded);
  EXPECT_EQ(degradations(slow, golden, 0.10).at(0), "mission.t_s 130.000 (golden 100.000)");
  RunSummary fewer = golden;
  fewer.metrics["mission.cleared"] = 15;
  EXPECT_EQ(classify(fewer, &golden, 0.10), Outcome::Degraded);
  EXPECT_EQ(classify({Verdict::Fail, {"serve"}, {}}, &golden, 0.10), Outcome::Failed);
  EXPECT_EQ(classify({Verdict::Fail, {"serve", "safety"}, {}}, &golden, 0.10), Outcome::Unsafe);
  EXPECT_EQ(classify({Verdict::Hang, {"cycles"}, {}}, &golden, 0.10), Outcome::Hang);
  EXPECT_EQ(classify({Verdict::Crash, {}, {}}, &golden, 0.10), Outcome::Crash);
}

TEST(Outcomes, ARunMissingAComparedMetricTheGoldenRunHasIsAnErrorNotMasked) {
  const RunSummary golden{Verdict::Pass, {}, {{"mission.t_s", 100.0}, {"estimator.mean_m", 0.15}}};
  const RunSummary renamed{Verdict::Pass, {}, {{"mission.time_s", 100.0}, {"estimator.mean_m", 0.15}}};
  EXPECT_EQ(classify(renamed, &golden, 0.10), Outcome::Error);
  EXPECT_EQ(incomparable(renamed, golden).value_or(""), "mission.t_s is missing from the run");
}

}  // namespace
}  // namespace hil::bench
