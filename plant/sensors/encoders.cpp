#include "plant/sensors/encoders.hpp"

#include <cmath>

#include "common/units.hpp"

namespace hil::sensors {

void EncoderDef::validate(const std::string& at) const {
  const Validator v(at);
  rate.validate(v.path("rate"));
  v.check(counts_per_rev >= 1 && counts_per_rev <= 1'000'000, "counts_per_rev", "must be in [1, 1e6]",
          counts_per_rev);
}

static std::int32_t counts(double angle, int per_rev) {
  const auto n = static_cast<std::int64_t>(std::floor(angle / (2.0 * kPi) * per_rev));
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(n));  // modulo 2^32, as the counter wraps
}

EncoderSample Encoders::sample(const plant::Truth& truth, SimTime t, Rng& /*rng: quantisation only*/) {
  return {{t, t + def_.rate.latency, seq_++},
          counts(truth.wheels[plant::kLeft].angle, def_.counts_per_rev),
          counts(truth.wheels[plant::kRight].angle, def_.counts_per_rev)};
}

}  // namespace hil::sensors
