#pragma once
// The paper's heading correction (eq. 8): a nonlinear PID whose gains come from a small fully
// connected network (2, 4, 5, 3). Inputs: the bearing error and the controller's previous
// output (for smoothness); outputs: Kp, Ki, Kd. The output is a target angular velocity,
// limited in magnitude and in rate of change; the wheels follow from (v, ω) elsewhere.
// Bearing convention: θ > 0 when the target lies to the side a positive ω turns towards, so
// dθ/dt = v·sin θ / L − ω (eq. 5).

#include <cstdint>

namespace fw {

struct NnPidWeights {
  float w1[4][2], b1[4];  // input → hidden 1 (tanh)
  float w2[5][4], b2[5];  // hidden 1 → hidden 2 (tanh)
  float w3[3][5], b3[3];  // hidden 2 → gains (logistic, scaled by the gain limits)
};
inline constexpr int kNnPidParameters = 4 * 2 + 4 + 5 * 4 + 5 + 3 * 5 + 3;  // 55
static_assert(sizeof(NnPidWeights) == kNnPidParameters * sizeof(float));

struct NnPidDef {
  float dt = 0.005f;           // s, the control period
  float omega_max = 2.0f;      // rad/s, target angular velocity limit
  float alpha_max = 5.0f;      // rad/s², its rate limit
  float error_scale = 1.0f;    // rad, network input normalisation of the error
  float kp_max = 6.0f;         // 1/s, gain ranges the network's outputs span
  float ki_max = 2.0f;         // 1/s²
  float kd_max = 0.5f;         // 1
  float integral_limit = 1.0f; // rad·s, anti-windup bound on Σe·T
};

// The weights trained by tools/train_pid (nn_pid_weights.inc).
const NnPidWeights& trainedNnPidWeights();

class NnPid {
 public:
  NnPid(const NnPidDef& def, const NnPidWeights& weights) : def_(def), w_(&weights) {}

  // One control period: the target angular velocity for bearing error `error` (rad).
  float update(float error);
  void reset();
  // Forgets the integral and the last error (a new target) but keeps the output, so the
  // angular-acceleration limit still holds across the change.
  void retarget();
  float kp() const { return gains_[0]; }
  float ki() const { return gains_[1]; }
  float kd() const { return gains_[2]; }
  float output() const { return u_; }

 private:
  void gains(float error);

  NnPidDef def_;
  const NnPidWeights* w_;
  float gains_[3] = {};
  float integral_ = 0.0f;    // Σ e·T
  float prev_error_ = 0.0f;
  float u_ = 0.0f;           // last output
  bool first_ = true;
};

}  // namespace fw
