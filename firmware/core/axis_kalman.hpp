#pragma once
// The paper's per-axis linear Kalman filter (eqs. 12–18): state [s, v] along one world axis,
// driven by the IMU acceleration projected on that axis, corrected by the GNSS position and by
// the encoder speed projected on that axis. A = [[1, Δt], [0, 1]], B = [Δt²/2, Δt], H = I,
// R diagonal; the two measurements are applied as sequential scalar updates (the same as the
// joint update for a diagonal R), each only when its sensor has delivered — GNSS comes at 10 Hz,
// the filter runs every 5 ms.

namespace fw {

struct AxisKalmanDef {
  float dt = 0.005f;       // s, the paper's Δt
  float p0_s = 1e-3f;      // P0 = diag(1e-3, 1e-3)
  float p0_v = 1e-3f;
  float q_s = 1e-3f;       // Q = diag(1e-3, 1e-3)
  float q_v = 1e-3f;
  float r_s = 3.0f;        // R = diag(3, 1e-2): GNSS position (m²), encoder speed ((m/s)²)
  float r_v = 1e-2f;
};

class AxisKalman {
 public:
  explicit AxisKalman(const AxisKalmanDef& def = {}) : def_(def) { reset(0.0f, 0.0f); }

  void reset(float s, float v);
  // x ← A x + B a; P ← A P Aᵀ + Q.
  void predict(float accel);
  void updatePosition(float s_measured);
  void updateVelocity(float v_measured);

  float position() const { return s_; }
  float velocity() const { return v_; }
  float p(int i, int j) const { return p_[i][j]; }

 private:
  void update(int row, float z, float r);

  AxisKalmanDef def_;
  float s_ = 0.0f, v_ = 0.0f;
  float p_[2][2] = {};
};

}  // namespace fw
