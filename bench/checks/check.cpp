#include "bench/checks/check.hpp"

#include <cstdio>

namespace hil::bench {

void fail(CheckResult& r, SimTime t, std::string what, const fwif::CanFrame* frame) {
  r.passed = false;
  if (r.evidence.size() < kMaxEvidence) r.evidence.push_back({t, std::move(what), frame ? fwif::toCandump(*frame) : ""});
}

double quantileMs(const std::vector<std::int64_t>& sorted_us, double q) {
  if (sorted_us.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(q * static_cast<double>(sorted_us.size() - 1));
  return static_cast<double>(sorted_us[i]) * 1e-3;
}

std::string formatSeconds(SimTime t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t.toSeconds());
  return buf;
}

}  // namespace hil::bench
