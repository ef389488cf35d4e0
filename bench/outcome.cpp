#include "bench/outcome.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace hil::bench {
namespace {

constexpr std::array<std::string_view, kOutcomes> kNames = {"masked", "degraded", "failed", "unsafe", "hang", "crash", "error"};

// The metrics compared with golden: larger is worse, except where `higher_is_better`.
struct Compared {
  const char* key;
  bool higher_is_better;
  double floor;     // absolute slack, so tiny golden values do not make noise a degradation
  bool relative;    // the campaign's tolerance applies (counts: any loss counts)
};
constexpr Compared kCompared[] = {
    {"mission.t_s", false, 1.0, true},         {"mission.cleared", true, 0.5, false},
    {"mission.speed_rate", true, 0.01, true},  {"estimator.mean_m", false, 0.02, true},
    {"estimator.max_m", false, 0.05, true},
};

}  // namespace

std::string_view toString(Outcome o) { return kNames[static_cast<std::size_t>(o)]; }

std::optional<Outcome> outcomeNamed(std::string_view s) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == s) return static_cast<Outcome>(i);
  return std::nullopt;
}

std::vector<std::string> degradations(const RunSummary& run, const RunSummary& golden, double tolerance) {
  std::vector<std::string> out;
  for (const Compared& c : kCompared) {
    const auto a = run.metrics.find(c.key), g = golden.metrics.find(c.key);
    if (a == run.metrics.end() || g == golden.metrics.end()) continue;
    const double slack = c.relative ? std::max(c.floor, tolerance * std::abs(g->second)) : c.floor;
    const bool worse = c.higher_is_better ? a->second < g->second - slack : a->second > g->second + slack;
    if (!worse) continue;
    char b[128];
    std::snprintf(b, sizeof b, "%s %.3f (golden %.3f)", c.key, a->second, g->second);
    out.push_back(b);
  }
  return out;
}

Outcome classify(const RunSummary& run, const RunSummary* golden, double tolerance) {
  if (run.verdict == "hang") return Outcome::Hang;
  if (run.verdict == "crash") return Outcome::Crash;
  if (run.verdict == "error") return Outcome::Error;
  if (std::find(run.failed_checks.begin(), run.failed_checks.end(), "safety") != run.failed_checks.end()) return Outcome::Unsafe;
  if (!run.failed_checks.empty()) return Outcome::Failed;
  if (golden != nullptr && !degradations(run, *golden, tolerance).empty()) return Outcome::Degraded;
  return Outcome::Masked;
}

}  // namespace hil::bench
