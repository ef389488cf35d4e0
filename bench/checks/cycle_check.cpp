// Cycle times: every periodic firmware message (a GenMsgCycleTime in the catalogue) arrives at
// its cycle time within the tolerance; the heartbeat counts up by one per FW_STATE and never
// falls silent longer than the heartbeat budget; the firmware never asks to be woken after its
// next periodic message is due. Times are the frames' arrivals (real time: their receive times);
// in real time a deviation measured while the bench itself was late is inconclusive, not failed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bench/checks/cycle_check.hpp"

#include "common/error.hpp"
#include "firmware_iface/catalogue.hpp"

namespace hil::bench {
namespace {

class CycleCheck final : public Check {
 public:
  CycleCheck(const CycleCheckDef& def, const fwif::Catalogue& catalogue) : def_(def) {
    r_.name = "cycles";
    for (const fwif::GroupInfo& g : fwif::groups()) {
      const fwif::Message* m = catalogue.messageOf(g.group);
      if (g.direction != fwif::Direction::FromFirmware || m == nullptr) continue;
      const int ms = catalogue.dbc().cycleTimeMs(*m);
      if (ms > 0) streams_.push_back({g.group, m->name, SimTime::ms(ms)});
    }
    char b[240];
    std::snprintf(b, sizeof b, "each periodic firmware message within ±%.3f ms of its DBC cycle time, no wake-up asked for after one is due; "
                  "heartbeat +1 per FW_STATE, gaps <= %.0f ms",
                  def.tolerance.toSeconds() * 1e3, def.heartbeat_gap.toSeconds() * 1e3);
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    for (const DecodedFrame& d : o.from_firmware) {
      for (Stream& s : streams_) {
        if (s.group != d.group) continue;
        if (s.count > 0) {
          const SimTime gap = d.at - s.last;
          s.intervals_us.push_back(gap.count());
          if (std::llabs((gap - s.cycle).count()) > def_.tolerance.count()) {
            char b[128];
            std::snprintf(b, sizeof b, "%s interval %.3f ms, cycle %.0f ms", s.name.c_str(), gap.toSeconds() * 1e3,
                          s.cycle.toSeconds() * 1e3);
            blame(o, s.last, d, b);
          }
        }
        ++s.count;
        s.last = d.at;
      }
      if (const auto state = d.as<fwif::views::FwState>()) heartbeat(o, *state, d);
    }
    judgeWakeup(o);
  }

  CheckResult finish(SimTime end, bool) override {
    std::string summary;
    for (Stream& s : streams_) {
      if (s.count == 0) {
        fail(r_, end, s.name + " never sent");
        continue;
      }
      if (end - s.last > s.cycle + def_.tolerance && end - s.last > def_.heartbeat_gap)
        fail(r_, end, s.name + " silent since " + formatSeconds(s.last));
      std::sort(s.intervals_us.begin(), s.intervals_us.end());
      const auto pct = [&](double q) { return quantileMs(s.intervals_us, q); };
      char b[160];
      std::snprintf(b, sizeof b, "%s%s %llu x, interval p50 %.3f / max %.3f ms", summary.empty() ? "" : "; ", s.name.c_str(),
                    static_cast<unsigned long long>(s.count), pct(0.5), pct(1.0));
      summary += b;
      r_.metrics[s.name + ".max_interval_ms"] = pct(1.0);
    }
    r_.summary = summary;
    r_.metrics["heartbeat.max_gap_ms"] = max_beat_gap_.toSeconds() * 1e3;
    r_.metrics["late_wakeups"] = static_cast<double>(late_wakeups_);
    return r_;
  }

 private:
  struct Stream {
    fwif::Group group;
    std::string name;
    SimTime cycle;
    std::uint64_t count = 0;
    SimTime last;
    std::vector<std::int64_t> intervals_us;
  };

  // A firmware that asks to sleep past its next periodic message relies on an input frame to
  // wake it in time: in lockstep the encoders do that every 5 ms, on a real bus nothing does.
  void judgeWakeup(const Observation& o) {
    if (o.wakeup == SimTime::max()) return;
    const Stream* due = nullptr;
    for (const Stream& s : streams_)
      if (s.count > 0 && (due == nullptr || s.last + s.cycle < due->last + due->cycle)) due = &s;
    if (due == nullptr || o.wakeup <= due->last + due->cycle + def_.tolerance) return;
    ++late_wakeups_;
    if (late_wakeups_ > 1) return;
    char b[160];
    std::snprintf(b, sizeof b, "asked to run next at %.3f s, after its next %s is due at %.3f s", o.wakeup.toSeconds(), due->name.c_str(),
                  (due->last + due->cycle).toSeconds());
    fail(r_, o.t, b);
  }

  // A timing failure in (since, d.at]: the firmware's, unless the bench itself was late then.
  void blame(const Observation& o, SimTime since, const DecodedFrame& d, const std::string& what) {
    failTiming(r_, o, since, d.at, what, d.frame);
  }

  void heartbeat(const Observation& o, const fwif::views::FwState& state, const DecodedFrame& d) {
    const SimTime t = d.at;
    const int beat = static_cast<int>(std::lround(state.heartbeat));
    if (have_beat_) {
      if (beat != (last_beat_ + 1) % 256) fail(r_, t, "heartbeat " + std::to_string(last_beat_) + " -> " + std::to_string(beat), d.frame);
      max_beat_gap_ = std::max(max_beat_gap_, t - last_beat_t_);
      if (t - last_beat_t_ > def_.heartbeat_gap) blame(o, last_beat_t_, d, "heartbeat silent for " + formatSeconds(t - last_beat_t_));
    }
    have_beat_ = true;
    last_beat_ = beat;
    last_beat_t_ = t;
  }

  CycleCheckDef def_;
  CheckResult r_;
  std::vector<Stream> streams_;
  bool have_beat_ = false;
  int last_beat_ = 0;
  SimTime last_beat_t_, max_beat_gap_;
  std::uint64_t late_wakeups_ = 0;  // stops at which the firmware asked to sleep past a periodic message
};

}  // namespace

void CycleCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(tolerance >= SimTime::zero(), "tolerance", "must be >= 0");
  v.check(heartbeat_gap > SimTime::zero(), "heartbeat_gap", "must be > 0");
}

std::unique_ptr<Check> makeCheck(const CycleCheckDef& def, const CheckContext& context) {
  return std::make_unique<CycleCheck>(def, context.catalogue);
}

}  // namespace hil::bench
