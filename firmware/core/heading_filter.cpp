#include "firmware/core/heading_filter.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace fw {

void HeadingFilter::reset(float yaw, float bias) {
  yaw_ = wrapPi(yaw);
  bias_ = bias;
  p_[0][0] = def_.mag_sigma * def_.mag_sigma;
  p_[0][1] = p_[1][0] = 0.0f;
  p_[1][1] = def_.initial_bias_sigma * def_.initial_bias_sigma;
}

void HeadingFilter::predict(float gyro_z, float dt) {
  yaw_ = wrapPi(yaw_ + (gyro_z - bias_) * dt);
  // F = [[1, −Δt], [0, 1]]; Q from the gyro noise over Δt and the bias random walk.
  const float p00 = p_[0][0] - dt * (p_[1][0] + p_[0][1]) + dt * dt * p_[1][1];
  const float p01 = p_[0][1] - dt * p_[1][1];
  p_[0][0] = p00 + def_.gyro_sigma * def_.gyro_sigma * dt * dt;
  p_[0][1] = p_[1][0] = p01;
  p_[1][1] += def_.bias_walk * def_.bias_walk * dt;
}

void HeadingFilter::updateYaw(float measured_yaw) {
  const float innovation = wrapPi(measured_yaw - yaw_);
  const float s = p_[0][0] + def_.mag_sigma * def_.mag_sigma;
  const float k0 = p_[0][0] / s, k1 = p_[1][0] / s;
  yaw_ = wrapPi(yaw_ + k0 * innovation);
  bias_ += k1 * innovation;
  const float p00 = (1.0f - k0) * p_[0][0];
  const float p01 = (1.0f - k0) * p_[0][1];
  const float p11 = p_[1][1] - k1 * p_[0][1];
  p_[0][0] = p00;
  p_[0][1] = p_[1][0] = p01;
  p_[1][1] = p11;
}

float HeadingFilter::yawSigma() const { return std::sqrt(p_[0][0]); }

float yawFromMagnetic(float magnetic_heading, float declination) {
  return wrapPi(0.5f * kPi - (magnetic_heading + declination));
}

}  // namespace fw
