// The firmware's own loop timing (LOOP_TIMING): its maximum loop time and its overrun count
// against their budgets. What its kernels cost (KERNEL_TIMING: the estimator's step with its Kalman
// filters, the NN-PID) is reported beside them, in the firmware's cycle counts, and not budgeted.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "bench/checks/loop_time_check.hpp"

#include "common/error.hpp"

namespace hil::bench {
namespace {

class LoopTimeCheck final : public Check {
 public:
  LoopTimeCheck(const LoopTimeCheckDef& def, int ceiling_us) : def_(def), ceiling_us_(ceiling_us) {
    r_.name = "loop_time";
    r_.budget = "LOOP_TIMING max <= " + std::to_string(def.max_us) + " us, overruns <= " + std::to_string(def.max_overruns);
  }

  void observe(const Observation& o) override {
    for (const DecodedFrame& d : o.from_firmware) {
      if (const auto k = d.as<fwif::views::KernelTiming>()) {  // the most over all reports: a reset starts them at 0
        ++kernel_reports_;
        estimator_peak_ = std::max(estimator_peak_, k->estimator_max);
        network_peak_ = std::max(network_peak_, k->network_max);
      }
      const auto timing = d.as<fwif::views::LoopTiming>();
      if (!timing) continue;
      ++reports_;
      const int max_us = static_cast<int>(std::lround(timing->max_us)), overruns = static_cast<int>(std::lround(timing->overruns));
      if (max_us > peak_) peak_ = max_us;
      overruns_ = overruns;
      if (max_us > def_.max_us && !slow_flagged_) {
        slow_flagged_ = true;
        fail(r_, o.t, "loop took " + atLeast(max_us) + " us", d.frame);
      }
      if (overruns > def_.max_overruns && !overrun_flagged_) {
        overrun_flagged_ = true;
        fail(r_, o.t, std::to_string(overruns) + " overruns", d.frame);
      }
    }
  }

  CheckResult finish(SimTime end, bool) override {
    if (reports_ == 0) fail(r_, end, "the firmware never reported its loop timing");
    char b[200];
    // Every loop at 0 us: the firmware's cycle counter is the bench's simulated time (lockstep),
    // where a loop takes no time at all; the budget says nothing about the real MCU then.
    std::snprintf(b, sizeof b, "%d reports, max loop %s us, %d overruns%s", reports_, atLeast(peak_).c_str(), overruns_,
                  reports_ > 0 && peak_ == 0 ? " (not judged in lockstep: every loop took 0 us of simulated time)" : "");
    r_.summary = b;
    r_.metrics = {{"max_us", peak_}, {"overruns", overruns_}};
    if (kernel_reports_ > 0) {
      if (estimator_peak_ == 0 && network_peak_ == 0)
        std::snprintf(b, sizeof b, "; kernels not measured in lockstep (0 cycles)");
      else
        std::snprintf(b, sizeof b, "; kernels at most (reported, not budgeted): estimator %.0f, NN-PID %.0f cycles",
                      estimator_peak_, network_peak_);
      r_.summary += b;
      r_.metrics["estimator_max_cycles"] = estimator_peak_;
      r_.metrics["network_max_cycles"] = network_peak_;
    }
    return r_;
  }

 private:
  // A value at the signal's limit is a saturated one: the loop took at least that long.
  std::string atLeast(int us) const { return (us >= ceiling_us_ ? ">=" : "") + std::to_string(us); }

  LoopTimeCheckDef def_;
  int ceiling_us_;  // us, MaxLoopUs's largest value in the firmware's DBC
  CheckResult r_;
  int reports_ = 0, peak_ = 0, overruns_ = 0;
  int kernel_reports_ = 0;
  double estimator_peak_ = 0, network_peak_ = 0;  // cycles, KERNEL_TIMING's maxima over all reports
  bool slow_flagged_ = false, overrun_flagged_ = false;
};

}  // namespace

void LoopTimeCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_us > 0 && max_overruns >= 0, "max_us", "needs max_us > 0, max_overruns >= 0");
}

std::unique_ptr<Check> makeCheck(const LoopTimeCheckDef& def, const CheckContext& ctx) {
  int ceiling_us = std::numeric_limits<int>::max();
  const auto& signals = fwif::info(fwif::Group::LoopTiming).signals;
  for (std::size_t slot = 0; slot < signals.size(); ++slot)
    if (signals[slot].name == "loop.max_us")
      if (const fwif::Signal* s = ctx.catalogue.signalOf(fwif::Group::LoopTiming, slot); s && s->maximum > 0)
        ceiling_us = static_cast<int>(std::lround(s->maximum));
  return std::make_unique<LoopTimeCheck>(def, ceiling_us);
}

}  // namespace hil::bench
