#include "firmware/core/nn_pid.hpp"

#include <cmath>

namespace fw {

namespace {

const NnPidWeights kTrained = {
#include "firmware/core/nn_pid_weights.inc"
};

float clampf(float x, float lo, float hi) { return x < lo ? lo : (x > hi ? hi : x); }

}  // namespace

const NnPidWeights& trainedNnPidWeights() { return kTrained; }

void NnPid::reset() {
  integral_ = prev_error_ = u_ = 0.0f;
  first_ = true;
}

void NnPid::gains(float error) {
  const float in[2] = {error / def_.error_scale, u_ / def_.omega_max};
  float h1[4], h2[5];
  for (int i = 0; i < 4; ++i) h1[i] = std::tanh(w_->w1[i][0] * in[0] + w_->w1[i][1] * in[1] + w_->b1[i]);
  for (int i = 0; i < 5; ++i) {
    float a = w_->b2[i];
    for (int j = 0; j < 4; ++j) a += w_->w2[i][j] * h1[j];
    h2[i] = std::tanh(a);
  }
  const float limit[3] = {def_.kp_max, def_.ki_max, def_.kd_max};
  for (int i = 0; i < 3; ++i) {
    float a = w_->b3[i];
    for (int j = 0; j < 5; ++j) a += w_->w3[i][j] * h2[j];
    gains_[i] = limit[i] / (1.0f + std::exp(-a));
  }
}

void NnPid::retarget() {
  integral_ = prev_error_ = 0.0f;
  first_ = true;
}

float NnPid::update(float error) {
  gains(error);
  const float t = def_.dt;
  integral_ = clampf(integral_ + error * t, -def_.integral_limit, def_.integral_limit);
  const float derivative = first_ ? 0.0f : (error - prev_error_) / t;
  first_ = false;
  prev_error_ = error;
  const float raw = gains_[0] * error + gains_[1] * integral_ + gains_[2] * derivative;
  const float step = def_.alpha_max * t;
  u_ = clampf(clampf(raw, u_ - step, u_ + step), -def_.omega_max, def_.omega_max);
  return u_;
}

}  // namespace fw
