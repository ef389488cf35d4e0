// Sensor-to-command latency: from each publish time of frames to the firmware (not the stop that
// delivered them: in latched delivery those come later) to its next wheel command; p50, p99 and
// max against the budget. The command's time is its arrival (real time: its receive time).
#include <algorithm>
#include <cstdio>
#include <deque>
#include <vector>

#include "bench/checks/latency_check.hpp"

#include "common/error.hpp"

namespace hil::bench {
namespace {

class LatencyCheck final : public Check {
 public:
  explicit LatencyCheck(const LatencyCheckDef& def) : def_(def) {
    r_.name = "latency";
    r_.budget = "sensor frame -> next wheel command <= " + formatSeconds(def.max);
  }

  void observe(const Observation& o) override {
    const DecodedFrame* command = nullptr;
    for (const DecodedFrame& d : o.from_firmware)
      if (d.group == fwif::Group::WheelCmd) {
        command = &d;
        break;
      }
    for (const fwif::TimedFrame& f : o.to_firmware)
      if (waiting_.empty() || waiting_.back() != f.at) waiting_.push_back(f.at);
    if (command != nullptr) answer(o, command->at);
  }

  CheckResult finish(SimTime end, bool) override {
    for (const SimTime since : waiting_)
      if (end - since > def_.max) fail(r_, end, "sensor frames at " + formatSeconds(since) + " never answered");
    std::sort(latencies_.begin(), latencies_.end());
    const auto pct = [&](double q) { return quantileMs(latencies_, q); };
    char b[128];
    std::snprintf(b, sizeof b, "%zu samples: p50 %.3f ms, p99 %.3f ms, max %.3f ms", latencies_.size(), pct(0.5), pct(0.99), pct(1.0));
    r_.summary = b;
    r_.metrics["p50_ms"] = pct(0.5);
    r_.metrics["p99_ms"] = pct(0.99);
    r_.metrics["max_ms"] = pct(1.0);
    if (latencies_.empty()) fail(r_, end, "no sensor frame was ever followed by a wheel command");
    return r_;
  }

 private:
  // A wheel command that arrived at `at` answers the sensor frames published up to then (in
  // real time, those sent at this stop go after it); a latency over budget while the bench
  // itself was late is inconclusive.
  void answer(const Observation& o, SimTime at) {
    const auto answered = std::upper_bound(waiting_.begin(), waiting_.end(), at);
    for (auto it = waiting_.begin(); it != answered; ++it) {
      const SimTime since = *it;
      const SimTime l = at - since;
      latencies_.push_back(l.count());
      if (l <= def_.max) continue;
      const std::string what = "no wheel command for " + formatSeconds(l) + " after sensor frames";
      failTiming(r_, o, since, at, what);
    }
    waiting_.erase(waiting_.begin(), answered);
  }

  LatencyCheckDef def_;
  CheckResult r_;
  std::vector<SimTime> waiting_;
  std::vector<std::int64_t> latencies_;
};

}  // namespace

void LatencyCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max > SimTime::zero(), "max", "must be > 0");
}

std::unique_ptr<Check> makeCheck(const LatencyCheckDef& def, const CheckContext&) {
  return std::make_unique<LatencyCheck>(def);
}

}  // namespace hil::bench
