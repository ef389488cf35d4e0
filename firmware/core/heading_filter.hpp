#pragma once
// Heading from the gyroscope and the magnetometer: a two-state Kalman filter on [ψ, b] — ENU yaw
// and the gyro's yaw-rate bias. The gyro drives the prediction every cycle (ψ += (ω − b)·Δt);
// each magnetic heading corrects ψ and, through the correlation, b. The magnetometer reads
// clockwise from magnetic north; the local declination turns it into true north and then ENU.

namespace fw {

struct HeadingFilterDef {
  float mag_sigma = 0.03f;        // rad, magnetic heading noise + residual bias
  float gyro_sigma = 0.0015f;     // rad/s, per sample
  float bias_walk = 1e-5f;        // rad/s per √s
  float initial_bias_sigma = 0.005f;  // rad/s
};

class HeadingFilter {
 public:
  explicit HeadingFilter(const HeadingFilterDef& def = {}) : def_(def) {}

  void reset(float yaw, float bias);
  void predict(float gyro_z, float dt);
  void updateYaw(float measured_yaw);

  float yaw() const { return yaw_; }   // rad in [−π, π)
  float bias() const { return bias_; } // rad/s
  float yawSigma() const;

 private:
  HeadingFilterDef def_;
  float yaw_ = 0.0f, bias_ = 0.0f;
  float p_[2][2] = {};
};

// ENU yaw of a compass heading (clockwise from magnetic north) with declination east-positive.
float yawFromMagnetic(float magnetic_heading, float declination);

}  // namespace fw
