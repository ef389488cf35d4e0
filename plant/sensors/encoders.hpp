#pragma once
// Wheel encoders: quantised cumulative counts of each wheel's rotation. They count the wheel,
// not the ground, so wheel slip shows up as counts that disagree with the motion.

#include <cstdint>
#include <string>

#include "common/random.hpp"
#include "plant/sensors/sample_stamp.hpp"
#include "plant/sensors/schedule.hpp"
#include "plant/truth.hpp"

namespace hil::sensors {

struct EncoderDef {
  RateDef rate{.rate_hz = 200.0};  // the firmware's 5 ms loop reads them every cycle
  // 11-pulse Hall encoder on the motor shaft, 1:30 gearbox, quadrature ×4 (JGB37-520 class).
  int counts_per_rev = 1320;

  // The keys of `sensors.encoders` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    rate.describe(a);
    a.field("counts_per_rev", counts_per_rev, "counts", "per wheel revolution");
  }

  void validate(const std::string& at = "encoders") const;
};

struct EncoderSample {
  SampleStamp stamp;
  std::int32_t left = 0;   // counts since start, wrapping like a 32-bit hardware counter
  std::int32_t right = 0;
};

class Encoders {
 public:
  explicit Encoders(const EncoderDef& def) : def_(def) { def.validate(); }
  EncoderSample sample(const plant::Truth& truth, SimTime t, Rng& rng);
  const EncoderDef& def() const { return def_; }

 private:
  EncoderDef def_;
  std::uint32_t seq_ = 0;
};

}  // namespace hil::sensors
