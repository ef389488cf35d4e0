#include "firmware/core/axis_kalman.hpp"

namespace fw {

void AxisKalman::reset(float s, float v) {
  s_ = s;
  v_ = v;
  p_[0][0] = def_.p0_s;
  p_[0][1] = p_[1][0] = 0.0f;
  p_[1][1] = def_.p0_v;
}

void AxisKalman::predict(float a) {
  const float dt = def_.dt;
  s_ += dt * v_ + 0.5f * dt * dt * a;
  v_ += dt * a;
  // A P Aᵀ with A = [[1, dt], [0, 1]], plus Q.
  const float p00 = p_[0][0] + dt * (p_[1][0] + p_[0][1]) + dt * dt * p_[1][1] + def_.q_s;
  const float p01 = p_[0][1] + dt * p_[1][1];
  const float p11 = p_[1][1] + def_.q_v;
  p_[0][0] = p00;
  p_[0][1] = p_[1][0] = p01;
  p_[1][1] = p11;
}

// Scalar update with H = e_row: K = P e / (e' P e + r).
void AxisKalman::update(int row, float z, float r) {
  const float x[2] = {s_, v_};
  const float innovation = z - x[row];
  const float denom = p_[row][row] + r;
  const float k0 = p_[0][row] / denom, k1 = p_[1][row] / denom;
  s_ += k0 * innovation;
  v_ += k1 * innovation;
  const float pr0 = p_[row][0], pr1 = p_[row][1];
  p_[0][0] -= k0 * pr0;
  p_[0][1] -= k0 * pr1;
  p_[1][0] -= k1 * pr0;
  p_[1][1] -= k1 * pr1;
}

void AxisKalman::updatePosition(float s) { update(0, s, def_.r_s); }
void AxisKalman::updateVelocity(float v) { update(1, v, def_.r_v); }

}  // namespace fw
