#include "fault_injection/campaign.hpp"

#include <set>

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace hil::faults {
namespace {

CampaignSpec spec(const std::string& yaml) { return parseCampaign(yaml, "c.yaml", HIL_SOURCE_DIR "/bench/scenarios"); }

TEST(Campaign, ExpandsScenariosFaultSetsAndSeedsWithGoldenRunsFirstAndStableIds) {
  const CampaignSpec c = spec(R"(
name: t
scenarios: [smoke.yaml, paper_arc.yaml]
seeds: {first: 3, count: 2}
fault_sets:
  - {name: a, faults: [{target: gnss, mode: dropout, at: 1 s, for: 1 s}]}
fault_matrix: {targets: [imu, camera], modes: [dropout], at: [10 s, serve_start], for: [1 s]}
)");
  EXPECT_EQ(c.fault_sets.size(), 5u);
  EXPECT_EQ(c.fault_sets[1].name, "imu.dropout@10s+1s");
  EXPECT_NE(c.fault_sets[2].faults_yaml.find("on: serve_start"), std::string::npos) << c.fault_sets[2].faults_yaml;
  const std::vector<RunSpec> runs = expand(c);
  ASSERT_EQ(runs.size(), 2u * 2u * 6u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(runs[static_cast<std::size_t>(i)].golden());
  EXPECT_EQ(runs[0].id, "smoke/none/seed3");
  EXPECT_EQ(runs[4].id, "smoke/a/seed3");
  std::set<std::string> ids;
  for (const RunSpec& r : runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), runs.size());
  const auto again = expand(c);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(again[i].id, runs[i].id);
}

TEST(Campaign, ShardsPartitionTheRunsExactlyOnce) {
  const CampaignSpec c = spec("scenarios: [smoke.yaml]\nseeds: [1, 2, 3]\nfault_matrix: {targets: [gnss, imu], modes: [dropout], at: [1 s], for: [1 s, 2 s]}\n");
  const auto all = expand(c);
  std::multiset<std::string> seen;
  for (int k = 1; k <= 4; ++k)
    for (const RunSpec& r : shard(all, k, 4)) seen.insert(r.id);
  EXPECT_EQ(seen.size(), all.size());
  for (const RunSpec& r : all) EXPECT_EQ(seen.count(r.id), 1u);
  EXPECT_THROW(shard(all, 5, 4), ConfigError);
}

TEST(Campaign, SamplesASeededSubsetOfTheFaultyRunsAndKeepsEveryGolden) {
  const std::string y = "scenarios: [smoke.yaml]\nseeds: [1, 2]\nsample: 3\nsample_seed: 9\n"
                        "fault_matrix: {targets: [gnss, imu, camera], modes: [dropout], at: [1 s, 2 s], for: [1 s]}\n";
  const auto a = expand(spec(y)), b = expand(spec(y));
  ASSERT_EQ(a.size(), 2u + 3u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].id, b[i].id);
  EXPECT_TRUE(a[0].golden() && a[1].golden());
}

TEST(Campaign, RefusesBadCampaignFilesWithFileLineAndKey) {
  const auto error = [](const std::string& y) {
    try {
      spec(y);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("scenarios: [missing.yaml]\n").find("cannot read"), std::string::npos);
  EXPECT_NE(error("scenarios: [smoke.yaml]\nseed: [1]\n").find("c.yaml:2:1: seed"), std::string::npos);
  EXPECT_NE(error("seeds: [1]\n").find("scenarios"), std::string::npos);
  EXPECT_NE(error("scenarios: [smoke.yaml]\nfault_sets: [{name: none, faults: []}]\n").find("golden run"), std::string::npos);
  EXPECT_EQ(error("scenarios: [smoke.yaml]\ntolerance: lots\n"), "c.yaml:2:12: tolerance: expected a number, got 'lots'");
  EXPECT_EQ(error("scenarios: [smoke.yaml]\nseeds: {first: 2}\n"), "c.yaml:2:8: seeds.count: missing: this key is required");
  EXPECT_EQ(error("scenarios: [smoke.yaml]\nseeds: {count: 0}\n"), "c.yaml:2:16: seeds.count: must be in [1, 100000]");
  EXPECT_EQ(error("scenarios: [smoke.yaml]\nfault_sets: [{name: a, faults: 3}]\n"),
            "c.yaml:2:32: fault_sets[0].faults: expected a list of faults");
  EXPECT_EQ(error("scenarios: [smoke.yaml]\nfault_matrix: {targets: [gnss], at: [1 s], for: [1 s]}\n"),
            "c.yaml:2:15: fault_matrix.modes: missing: this key is required");
  EXPECT_EQ(error("scenarios: [smoke.yaml]\nsample: 1\nsample: 2\n"), "c.yaml:3:1: sample: given twice (only one would count)");
}

TEST(Campaign, KeepsAListedFaultSetsTextAndTheMatrixMagnitude) {
  const CampaignSpec c = spec("scenarios: [smoke.yaml]\nfault_sets:\n  - name: a\n    faults:\n      - {target: imu, mode: noise, magnitude: 0.5}\n"
                              "fault_matrix: {targets: [gnss], modes: [bias], at: [1 s], for: [2 s], magnitude: 0.25}\n");
  ASSERT_EQ(c.fault_sets.size(), 2u);
  EXPECT_EQ(c.fault_sets[0].faults_yaml, "- {target: imu, mode: noise, magnitude: 0.5}");  // as the file wrote it
  EXPECT_EQ(c.fault_sets[1].faults_yaml, "[{target: gnss, mode: bias, at: 1 s, for: 2 s, magnitude: 0.25}]");
}

}  // namespace
}  // namespace hil::faults
