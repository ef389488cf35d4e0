#include "firmware/core/pose_estimator.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"
#include "firmware/core/elapsed.hpp"
#include "firmware/core/robot_messages.hpp"

namespace fw {

PoseEstimator::PoseEstimator(const NavigationConfig& nav, const DriveConfig& drive)
    : nav_(nav),
      drive_(drive),
      frame_(nav.origin_lat_e7, nav.origin_lon_e7),
      x_(nav.axis),
      y_(nav.axis),
      heading_({.mag_sigma = nav.mag_sigma, .gyro_sigma = nav.gyro_sigma, .bias_walk = nav.gyro_bias_walk}) {}

// The counts are sampled every ENCODERS cycle, so two samples are a whole number of cycles apart
// (one, or more after lost frames) whatever jitter the link adds to their arrival: frames read
// in a burst (a late bus, a descheduled task) must not read as a burst of speed.
std::uint64_t PoseEstimator::samplingInterval(std::uint64_t arrived_us) {
  constexpr std::uint64_t kPeriodUs = msg::Encoders::kCycleTimeMs * 1000u;
  if (kPeriodUs == 0) return arrived_us;  // a DBC that gives no cycle: the arrival is all there is
  const std::uint64_t cycles = (arrived_us + kPeriodUs / 2) / kPeriodUs;
  return (cycles > 0 ? cycles : 1) * kPeriodUs;
}

void PoseEstimator::onEncoders(std::int32_t left, std::int32_t right, std::uint64_t now_us) {
  if (have_encoders_ && now_us > last_encoder_us_) {
    // Wrapping differences: the counters are free-running 32-bit hardware counters.
    const auto dl = static_cast<std::int32_t>(static_cast<std::uint32_t>(left) - static_cast<std::uint32_t>(last_left_));
    const auto dr = static_cast<std::int32_t>(static_cast<std::uint32_t>(right) - static_cast<std::uint32_t>(last_right_));
    const float metres_per_count = 2.0f * kPi * drive_.wheel_radius / static_cast<float>(drive_.counts_per_rev);
    const float dt = static_cast<float>(samplingInterval(now_us - last_encoder_us_)) * 1e-6f;
    // Summed as floats: a counter that jumps (a glitch, a reset) must not overflow an int32
    // (found by fuzzing); below 2^24 counts both sums are exact and give the same speed.
    const float l = static_cast<float>(dl), r = static_cast<float>(dr);
    speed_ = 0.5f * (l + r) * metres_per_count / dt;
    encoder_yaw_rate_ = (r - l) * metres_per_count / dt / drive_.track_width;
    new_speed_ = true;
  }
  have_encoders_ = true;
  last_left_ = left;
  last_right_ = right;
  last_encoder_us_ = now_us;
}

void PoseEstimator::onFix(std::int32_t lat_e7, std::int32_t lon_e7) {
  fix_ = frame_.toLocal(lat_e7, lon_e7);
  new_fix_ = true;
  if (!started_) {
    cal_x_ += fix_.x;
    cal_y_ += fix_.y;
    ++cal_fixes_;
  }
}

void PoseEstimator::onMagnetic(float heading) {
  mag_yaw_ = yawFromMagnetic(heading, nav_.declination);
  new_mag_ = true;
  if (!started_) {
    cal_cos_ += std::cos(mag_yaw_);
    cal_sin_ += std::sin(mag_yaw_);
    ++cal_mags_;
  }
}

void PoseEstimator::start() {
  const float n = static_cast<float>(cal_fixes_ > 0 ? cal_fixes_ : 1);
  x_.reset(cal_x_ / n, 0.0f);
  y_.reset(cal_y_ / n, 0.0f);
  const float bias = cal_gyros_ > 0 ? cal_gyro_ / static_cast<float>(cal_gyros_) : 0.0f;
  heading_.reset(std::atan2(cal_sin_, cal_cos_), bias);
  started_ = true;
  new_fix_ = new_mag_ = new_speed_ = false;
}

bool PoseEstimator::imuStale(std::uint64_t now_us) const { return !have_imu_ || elapsedUs(now_us, imu_us_) > kImuStaleUs; }

void PoseEstimator::cycle(std::uint64_t now_us) {
  const bool stale = imuStale(now_us);
  if (!started_) {
    if (!stale) {
      cal_gyro_ += gyro_z_;  // standing still: the mean rate is the bias
      ++cal_gyros_;
    }
    return;
  }
  // The filter subtracts its bias estimate from what it is given: hand it the encoders' rate
  // with that bias added when the gyro is out.
  heading_.predict(stale ? encoder_yaw_rate_ + heading_.bias() : gyro_z_, nav_.axis.dt);
  if (new_mag_) heading_.updateYaw(mag_yaw_);
  const float c = std::cos(heading_.yaw()), s = std::sin(heading_.yaw());
  const float fwd = stale ? 0.0f : accel_fwd_, left = stale ? 0.0f : accel_left_;
  x_.predict(c * fwd - s * left);
  y_.predict(s * fwd + c * left);
  if (new_fix_) {
    x_.updatePosition(fix_.x);
    y_.updatePosition(fix_.y);
  }
  if (new_speed_) {
    x_.updateVelocity(c * speed_);
    y_.updateVelocity(s * speed_);
  }
  new_fix_ = new_mag_ = new_speed_ = false;
}

}  // namespace fw
