#pragma once
// A periodic sampling schedule on the grid phase + round(k · 1 s / rate). A sample is taken at
// the first plant time at or after each grid point (so with 1 ms steps a 30 Hz camera alternates
// 33 and 34 ms intervals) and published `latency` after it is taken. Grid points are computed
// from k, never accumulated, so the rate does not drift. A plant step longer than the period
// skips grid points: the sensor then samples once per step.

#include <cmath>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "common/sim_time.hpp"

namespace hil::sensors {

struct RateDef {
  double rate_hz = 10.0;          // samples per second
  SimTime latency;                // from validity to publication
  SimTime phase;                  // offset of the first sample from t = 0

  // Keys of every sensor's section (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("rate_hz", rate_hz, "Hz", "samples per second");
    a.field("latency", latency, "", "from validity to publication");
    a.field("phase", phase, "", "offset of the first sample from t = 0");
  }

  void validate(const std::string& at) const {
    const Validator v(at);
    v.check(rate_hz > 0.0 && rate_hz <= 100000.0, "rate_hz", "must be in (0, 100000]", rate_hz);
    v.check(latency >= SimTime::zero(), "latency", "must be >= 0", latency.toSeconds());
    v.check(phase >= SimTime::zero(), "phase", "must be >= 0", phase.toSeconds());
  }
};

class Schedule {
 public:
  explicit Schedule(const RateDef& def) : rate_hz_(def.rate_hz), phase_(def.phase), latency_(def.latency) {}

  // Whether a sample is due at plant time t; if so, moves past every grid point up to t.
  bool take(SimTime t) {
    if (t < next()) return false;
    while (next() <= t) ++k_;
    return true;
  }
  SimTime next() const { return phase_ + SimTime::us(std::llround(static_cast<double>(k_) * 1e6 / rate_hz_)); }
  SimTime latency() const { return latency_; }

 private:
  double rate_hz_;
  SimTime phase_;
  SimTime latency_;
  std::int64_t k_ = 0;  // index of the next grid point
};

}  // namespace hil::sensors
