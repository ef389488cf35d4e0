#include "bench/checks/check.hpp"

#include <cstdio>

#include "bench/realtime_pacer.hpp"

namespace hil::bench {

std::string_view toString(CheckStatus s) {
  switch (s) {
    case CheckStatus::Passed: return "passed";
    case CheckStatus::Failed: return "failed";
    case CheckStatus::Inconclusive: return "inconclusive";
    case CheckStatus::NotJudged: return "not judged";
  }
  return "?";
}

namespace {

class NotJudged final : public Check {
 public:
  NotJudged(std::string name, std::string why) {
    r_.name = std::move(name);
    r_.status = CheckStatus::NotJudged;
    r_.summary = "not judged: " + std::move(why);
  }
  void observe(const Observation&) override {}
  CheckResult finish(SimTime, bool) override { return r_; }

 private:
  CheckResult r_;
};

}  // namespace

std::unique_ptr<Check> notJudged(std::string name, std::string why) {
  return std::make_unique<NotJudged>(std::move(name), std::move(why));
}

void fail(CheckResult& r, SimTime t, std::string what, const fwif::CanFrame* frame) {
  r.status = CheckStatus::Failed;
  Evidence e{t, std::move(what), frame ? fwif::toCandump(*frame) : ""};
  if (r.evidence.size() < kMaxEvidence) {
    r.evidence.push_back(std::move(e));
    return;
  }
  // Full: a failure takes the place of the last inconclusive moment, so the evidence shows why it failed.
  for (auto it = r.evidence.rbegin(); it != r.evidence.rend(); ++it)
    if (it->excused) {
      *it = std::move(e);
      return;
    }
}

void inconclusive(CheckResult& r, SimTime t, const std::string& what, const std::string& late) {
  if (r.status == CheckStatus::Passed) r.status = CheckStatus::Inconclusive;
  if (r.evidence.size() < kMaxEvidence) r.evidence.push_back({t, what + ", not judged: " + late, "", true});
}

void failTiming(CheckResult& r, const Observation& o, SimTime since, SimTime at, const std::string& what,
                const fwif::CanFrame* frame) {
  if (const auto late = o.bench ? o.bench->during(since, at) : std::nullopt) inconclusive(r, at, what, *late);
  else fail(r, at, what, frame);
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
