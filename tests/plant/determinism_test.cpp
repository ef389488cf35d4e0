#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "determinism_scenario.hpp"

namespace hil::plant {
namespace {

std::string hex(const testing::DeterminismResult& r) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx %016llx", static_cast<unsigned long long>(r.final_truth_hash),
                static_cast<unsigned long long>(r.history_hash));
  return buf;
}

std::string runProbe(const std::string& seed) {
  const std::string cmd = std::string(HIL_DETERMINISM_PROBE) + " " + seed;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return "popen failed";
  std::array<char, 128> buf{};
  std::string out;
  while (std::fgets(buf.data(), buf.size(), pipe.get()) != nullptr) out += buf.data();
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

TEST(PlantDeterminism, SameSeedGivesBitIdenticalTruthTwiceInOneProcess) {
  const auto a = testing::runDeterminismScenario(1);
  const auto b = testing::runDeterminismScenario(1);
  EXPECT_EQ(a.final_truth_hash, b.final_truth_hash);
  EXPECT_EQ(a.history_hash, b.history_hash);
  // The scenario exercises the mechanisms, or the hash would prove little.
  EXPECT_GT(a.captured, 5);
  EXPECT_GT(a.launched, 2);
  EXPECT_GT(a.collisions, 0);
}

TEST(PlantDeterminism, SameSeedGivesBitIdenticalTruthAcrossProcesses) {
  const std::string here = hex(testing::runDeterminismScenario(1));
  EXPECT_EQ(runProbe("1"), here);
  EXPECT_EQ(runProbe("1"), here);
}

TEST(PlantDeterminism, DifferentSeedGivesDifferentTruth) {
  EXPECT_NE(testing::runDeterminismScenario(1).final_truth_hash,
            testing::runDeterminismScenario(2).final_truth_hash);
}

}  // namespace
}  // namespace hil::plant
