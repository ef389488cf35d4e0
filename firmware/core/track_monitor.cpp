#include "firmware/core/track_monitor.hpp"

#include "firmware/core/elapsed.hpp"

#include <cmath>

namespace fw {

void TrackMonitor::onStartRange(float range, bool valid, std::uint64_t now_us) {
  if (!valid) return;
  // A ball more or fewer moves the range by a diameter (4 cm); the laser's noise at the empty
  // track's 0.33 m is σ ≈ 5 mm. A radius (2 cm) tells the two apart; half a radius (1.9 σ)
  // restarted the debounce on most samples and left the count stale for seconds after a serve.
  if (std::fabs(range - candidate_) > c_.ball_radius) {
    candidate_ = range;
    candidate_since_ = now_us;
  } else if (elapsedUs(now_us, candidate_since_) >= c_.full_debounce_us) {
    settled_ = candidate_;
  }
  if (range >= c_.full_range) short_since_ = kNever;
  else if (short_since_ == kNever) short_since_ = now_us;
}

void TrackMonitor::onEndRange(float range, bool valid, std::uint64_t now_us) {
  if (!valid) return;
  end_valid_us_ = now_us;
  if (std::fabs(range - end_last_) >= 0.0005f) end_same_since_ = now_us;  // half the 1 mm resolution
  end_last_ = range;
  if (range <= c_.empty_range) clear_since_ = kNever;
  else if (clear_since_ == kNever) clear_since_ = now_us;
}

int TrackMonitor::ballsInTrack() const {
  if (settled_ < 0.0f) return 0;
  const float diameter = 2.0f * c_.ball_radius;
  const float length = static_cast<float>(c_.track_capacity) * diameter + c_.start_gap;
  const float n = std::nearbyint((length - settled_) / diameter);
  return n < 0.0f ? 0 : static_cast<int>(n);
}

}  // namespace fw
