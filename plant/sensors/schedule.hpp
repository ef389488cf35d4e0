#pragma once
// A periodic sampling schedule on the nominal grid phase + k·period. A sample is taken at the
// first plant time at or after each grid point (so with 1 ms steps a 30 Hz camera alternates
// 33 and 34 ms intervals but never drifts), and published `latency` after it is taken.

#include <string>

#include "common/error.hpp"
#include "common/sim_time.hpp"

namespace hil::sensors {

struct RateDef {
  double rate_hz = 10.0;          // samples per second
  SimTime latency;                // from validity to publication
  SimTime phase;                  // offset of the first sample from t = 0

  SimTime period() const { return SimTime::seconds(1.0 / rate_hz); }
  void validate(const std::string& at) const {
    const Validator v(at);
    v.check(rate_hz > 0.0 && rate_hz <= 100000.0, "rate_hz", "must be in (0, 100000]", rate_hz);
    v.check(latency >= SimTime::zero(), "latency", "must be >= 0", latency.toSeconds());
    v.check(phase >= SimTime::zero(), "phase", "must be >= 0", phase.toSeconds());
  }
};

class Schedule {
 public:
  explicit Schedule(const RateDef& def) : period_(def.period()), latency_(def.latency), next_(def.phase) {}

  // Whether a sample is due at plant time t; if so, moves past every grid point up to t.
  bool take(SimTime t) {
    if (t < next_) return false;
    next_ += period_ * ((t - next_) / period_ + 1);
    return true;
  }
  SimTime next() const { return next_; }
  SimTime latency() const { return latency_; }

 private:
  SimTime period_;
  SimTime latency_;
  SimTime next_;
};

}  // namespace hil::sensors
