#pragma once
// report.json, the run-result schema "hilbench.report/1", written and read in one place: a run
// writes it (reportJson), a campaign reads it back (readReport) into typed values. Reading is
// strict — another schema, a missing or mistyped field, an unknown verdict, or a check that ran
// without a metric a campaign compares is a ReportError naming the file and the field — so a
// renamed metric can never make every run silently "masked".

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bench/outcome.hpp"
#include "bench/run.hpp"
#include "bench/scenario.hpp"

namespace hil::bench {

inline constexpr std::string_view kReportSchema = "hilbench.report/1";

struct ReportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ReportedRun {
  RunSummary summary;  // verdict, failed checks, flattened metrics
  std::string reason;
  std::string firmware, firmware_hash;  // identity in words, FNV-1a hex of its executable
  std::string catalogue, catalogue_hash;  // "DBC + signal map" in words, FNV-1a hex of their texts
  std::vector<std::string> dbc_warnings;  // what the DBC reader tolerated, file:line:column
  double sim_s = 0.0;                   // simulated time reached
};

std::string reportJson(const Scenario& s, const RunResult& r);
// Throws ReportError.
ReportedRun readReport(const std::filesystem::path& path);
ReportedRun parseReport(std::string_view json, const std::string& name);  // `name` for errors

std::string hexHash(std::uint64_t v);  // 16 lower-case hex digits
double realTimeFactor(const RunResult& r);  // simulated / wall seconds; 0 when no wall time passed

}  // namespace hil::bench
