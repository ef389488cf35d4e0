#pragma once
// What a run under faults came to, judged against the fault-free golden run of the same
// scenario and seed: masked (every check passed and the mission metrics are within tolerance
// of golden), degraded (checks passed, metrics worse beyond tolerance), failed (a mission or
// timing check failed), unsafe (a safety check failed), hang, crash; error when the bench
// itself could not run it.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hil::bench {

enum class Outcome : std::uint8_t { Masked, Degraded, Failed, Unsafe, Hang, Crash, Error };
inline constexpr int kOutcomes = 7;
std::string_view toString(Outcome o);
std::optional<Outcome> outcomeNamed(std::string_view s);
// Masked < Degraded < Failed < Unsafe < Hang < Crash < Error: a larger one is a regression.
inline int severity(Outcome o) { return static_cast<int>(o); }

struct RunSummary {
  std::string verdict;                      // report.json's: pass, fail, hang, crash, error
  std::vector<std::string> failed_checks;
  std::map<std::string, double> metrics;    // report.json's flattened metrics
};

Outcome classify(const RunSummary& run, const RunSummary* golden, double tolerance);

// Why a run counts as degraded (the metrics that got worse), for reports.
std::vector<std::string> degradations(const RunSummary& run, const RunSummary& golden, double tolerance);

}  // namespace hil::bench
