// A run's signals over time (--record): signals.csv's rows, columns and values held to the
// run's own checks and fault windows; run.mcap is read by @mcap/core in the external tests
// (tests/external/check_mcap.mjs).
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "bench/run.hpp"
#include "bench/run_report.hpp"
#include "bench/report.hpp"
#include "common/text_file.hpp"
#include "tests/bench/run_helpers.hpp"

namespace hil::bench {
namespace {

using run_helpers::check;
using run_helpers::shipped;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name || header[i].rfind(name + " [", 0) == 0) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv readCsv(const std::filesystem::path& path) {
  Csv csv;
  std::istringstream in(readTextFile(path).value());
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();  // getline drops a last empty cell
    (csv.header.empty() ? csv.header : csv.rows.emplace_back()) = cells;
  }
  return csv;
}

TEST(Recording, SignalsCsvHasARowEvery20MsWithTheTruthTheFirmwaresSignalsAndItsStatesByName) {
  const Scenario s = shipped("smoke.yaml");
  const auto out = run_helpers::outDir("recording_test", "smoke");
  const RunResult r = runScenario(s, {out, false, RecordFormats::Csv});
  writeReports(s, r, out);
  const Csv csv = readCsv(out / "signals.csv");
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.header.front(), "t [s]");
  EXPECT_EQ(csv.header.back(), "faults");
  EXPECT_EQ(csv.rows.size(), static_cast<std::size_t>(r.reached / SimTime::ms(20)) + 1);  // 0, 20 ms, … up to the end
  for (const auto& row : csv.rows) ASSERT_EQ(row.size(), csv.header.size());
  // Every firmware→bench signal of robot.dbc has its column, named as the bench names it.
  for (const char* name : {"wheel_cmd.left_rpm", "mech_cmd.brush", "fw_state.state", "pose.x", "loop.max_us"}) csv.column(name);
  std::set<std::string> states;
  for (const auto& row : csv.rows) states.insert(row[csv.column("fw_state.state")]);
  states.erase("");  // before the first FW_STATE
  EXPECT_TRUE(states.count("Scan") && states.count("Collect") && states.count("Serve")) << states.size();
  for (const std::string& st : states) EXPECT_TRUE(std::isalpha(static_cast<unsigned char>(st[0]))) << st << ": a state by number";
  // The truth and the estimate's error agree with what the run's checks measured.
  EXPECT_EQ(csv.rows.back()[csv.column("truth.cleared")], "3");
  double sum = 0, n = 0, worst = 0;
  for (const auto& row : csv.rows)
    if (const std::string& e = row[csv.column("estimate.error")]; !e.empty()) sum += std::stod(e), ++n, worst = std::max(worst, std::stod(e));
  const CheckResult& est = check(r, "estimator");
  EXPECT_NEAR(sum / n, est.metrics.at("mean_m"), 0.02);  // sampled at 50 Hz, the check at every estimate
  EXPECT_LE(worst, est.metrics.at("max_m") + 1e-6);
}

TEST(Recording, TheFaultsColumnNamesEachFaultExactlyWhileItsWindowIsOpen) {
  const Scenario s = loadScenario(HIL_SOURCE_DIR "/tests/mutation/smoke_imu_dropout.yaml");
  const auto out = run_helpers::outDir("recording_test", "faults");
  const RunResult r = runScenario(s, {out, false, RecordFormats::Csv});
  writeReports(s, r, out);
  ASSERT_FALSE(r.fault_windows.empty());
  const Csv csv = readCsv(out / "signals.csv");
  std::size_t inside = 0;
  for (const auto& row : csv.rows) {
    const SimTime t = SimTime::us(std::llround(std::stod(row[0]) * 1e6));
    bool open = false;
    for (const faults::AppliedWindow& w : r.fault_windows) open = open || (w.opened <= t && t < w.closed);
    EXPECT_EQ(!row.back().empty(), open) << "at " << row[0] << " s: '" << row.back() << "'";
    if (open) {
      EXPECT_EQ(row.back(), r.fault_windows.front().fault);
      ++inside;
    }
  }
  EXPECT_GT(inside, 0u);
}

TEST(Recording, NoneWritesNoSignalsAndMcapWritesOnlyTheMcap) {
  const Scenario s = shipped("smoke.yaml");
  for (const auto& [formats, csv, mcap] : {std::tuple{RecordFormats::None, false, false}, {RecordFormats::Mcap, false, true}}) {
    const auto out = run_helpers::outDir("recording_test", formats == RecordFormats::None ? "none" : "mcap");
    const RunResult r = runScenario(s, {out, false, formats});
    writeReports(s, r, out);
    EXPECT_EQ(std::filesystem::exists(out / "signals.csv"), csv);
    EXPECT_EQ(std::filesystem::exists(out / "run.mcap"), mcap);
    if (mcap) {
      EXPECT_EQ(readTextFile(out / "run.mcap").value().substr(0, 8), std::string("\x89MCAP0\r\n", 8));
    }
  }
}

}  // namespace
}  // namespace hil::bench
