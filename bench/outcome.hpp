#pragma once
// What a run under faults came to, judged against the fault-free golden run of the same
// scenario and seed: masked (every check passed and the mission metrics are within tolerance
// of golden), degraded (checks passed, metrics worse beyond tolerance), failed (a mission or
// timing check failed), unsafe (a safety check failed), hang, crash; error when the bench
// itself could not run it.

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench/checks/metrics.hpp"
#include "bench/verdict.hpp"

namespace hil::bench {

enum class Outcome : std::uint8_t { Masked, Degraded, Failed, Unsafe, Hang, Crash, Error };
inline constexpr int kOutcomes = 7;
std::string_view toString(Outcome o);
std::optional<Outcome> outcomeNamed(std::string_view s);
// Masked < Degraded < Failed < Unsafe < Hang < Crash < Error: a larger one is a regression.
inline int severity(Outcome o) { return static_cast<int>(o); }

struct RunSummary {
  Verdict verdict = Verdict::Error;
  std::vector<std::string> failed_checks;
  std::map<std::string, double> metrics;    // report.json's flattened metrics ("mission.t_s")
};

// A metric compared with golden: larger is worse, except where `higher_is_better`.
struct ComparedMetric {
  MetricKey key;
  bool higher_is_better;
  double floor;   // absolute slack, so tiny golden values do not make noise a degradation
  bool relative;  // the campaign's tolerance applies (counts: any loss counts)
};
// Every compared metric. A report whose check ran without one of its metrics is unreadable
// (run_report.hpp), so a metric absent here means its check was not enabled in the scenario.
std::span<const ComparedMetric> comparedMetrics();

Outcome classify(const RunSummary& run, const RunSummary* golden, double tolerance);

// Why a run and its golden run cannot be compared: a compared metric one has and the other
// lacks (a check enabled in one of them only); nullopt when they can.
std::optional<std::string> incomparable(const RunSummary& run, const RunSummary& golden);

// Why a run counts as degraded (the metrics that got worse), for reports.
std::vector<std::string> degradations(const RunSummary& run, const RunSummary& golden, double tolerance);

}  // namespace hil::bench
