#include "plant/sensors/laser.hpp"

#include <algorithm>

namespace hil::sensors {

void LaserDef::validate(const std::string& at) const {
  const Validator v(at);
  rate.validate(v.path("rate"));
  v.check(noise >= 0.0, "noise", "must be >= 0", noise);
  v.check(noise_per_m >= 0.0, "noise_per_m", "must be >= 0", noise_per_m);
  v.check(max_range > 0.0, "max_range", "must be > 0", max_range);
  v.check(dropout_prob >= 0.0 && dropout_prob <= 1.0, "dropout_prob", "must be in [0, 1]", dropout_prob);
}

LaserSample Laser::sample(const plant::Truth& truth, SimTime t, Rng& rng) {
  const double truth_range =
      which_ == TrackLaser::Start ? truth.storage.start_distance : truth.storage.end_distance;
  // Always draw both numbers, so one reading's outcome never shifts the next one's noise.
  const double noise = rng.normal() * (def_.noise + def_.noise_per_m * truth_range);
  const bool lost = rng.bernoulli(def_.dropout_prob);
  LaserSample s{{t, t + def_.rate.latency, seq_++}, which_, RangeStatus::Valid, 0.0};
  if (lost || truth_range > def_.max_range) {
    s.status = RangeStatus::OutOfRange;
    s.range = def_.max_range;
  } else {
    s.range = std::clamp(truth_range + noise, 0.0, def_.max_range);
  }
  return s;
}

}  // namespace hil::sensors
