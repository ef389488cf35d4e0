#include "bench/outcome.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace hil::bench {
namespace {

constexpr std::array<std::string_view, kOutcomes> kNames = {"masked", "degraded", "failed", "unsafe", "hang", "crash", "error"};

constexpr ComparedMetric kCompared[] = {
    {metric::kMissionTime, false, 1.0, true},      {metric::kBallsCleared, true, 0.5, false},
    {metric::kSpeedRate, true, 0.01, true},        {metric::kPoseErrorMean, false, 0.02, true},
    {metric::kPoseErrorMax, false, 0.05, true},
};

}  // namespace

std::span<const ComparedMetric> comparedMetrics() { return kCompared; }

std::string_view toString(Outcome o) { return kNames[static_cast<std::size_t>(o)]; }

std::optional<Outcome> outcomeNamed(std::string_view s) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == s) return static_cast<Outcome>(i);
  return std::nullopt;
}

std::vector<std::string> degradations(const RunSummary& run, const RunSummary& golden, double tolerance) {
  std::vector<std::string> out;
  for (const ComparedMetric& c : kCompared) {
    const std::string key = c.key.path();
    const auto a = run.metrics.find(key), g = golden.metrics.find(key);
    if (a == run.metrics.end() || g == golden.metrics.end()) continue;  // unequal presence: classify() says error
    const double slack = c.relative ? std::max(c.floor, tolerance * std::abs(g->second)) : c.floor;
    const bool worse = c.higher_is_better ? a->second < g->second - slack : a->second > g->second + slack;
    if (!worse) continue;
    char b[128];
    std::snprintf(b, sizeof b, "%s %.3f (golden %.3f)", key.c_str(), a->second, g->second);
    out.push_back(b);
  }
  return out;
}

std::optional<std::string> incomparable(const RunSummary& run, const RunSummary& golden) {
  for (const ComparedMetric& c : kCompared) {
    const std::string key = c.key.path();
    const bool in_run = run.metrics.count(key) != 0, in_golden = golden.metrics.count(key) != 0;
    if (in_run != in_golden) return key + (in_run ? " is missing from the golden run" : " is missing from the run");
  }
  return std::nullopt;
}

Outcome classify(const RunSummary& run, const RunSummary* golden, double tolerance) {
  switch (run.verdict) {
    case Verdict::Hang: return Outcome::Hang;
    case Verdict::Crash: return Outcome::Crash;
    case Verdict::Error: case Verdict::Inconclusive: return Outcome::Error;  // the bench could not judge it
    case Verdict::Pass: case Verdict::Fail: break;
  }
  if (std::find(run.failed_checks.begin(), run.failed_checks.end(), "safety") != run.failed_checks.end()) return Outcome::Unsafe;
  if (!run.failed_checks.empty()) return Outcome::Failed;
  if (golden != nullptr && incomparable(run, *golden)) return Outcome::Error;
  if (golden != nullptr && !degradations(run, *golden, tolerance).empty()) return Outcome::Degraded;
  return Outcome::Masked;
}

}  // namespace hil::bench
