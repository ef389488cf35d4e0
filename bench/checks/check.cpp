#include "bench/checks/check.hpp"

#include <cstdio>

namespace hil::bench {

void fail(CheckResult& r, SimTime t, std::string what, const fwif::CanFrame* frame) {
  r.passed = false;
  if (r.evidence.size() < kMaxEvidence) r.evidence.push_back({t, std::move(what), frame ? fwif::toCandump(*frame) : ""});
}

std::string formatSeconds(SimTime t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t.toSeconds());
  return buf;
}

}  // namespace hil::bench
