#pragma once
// From "go to that point" to wheel speeds: the bearing of the target in the robot frame
// (eqs. 6–7), the nonlinear PID of eq. 8 turning it into a target angular velocity, a forward
// speed that slows near the target and when it lies far off the nose, and the differential
// drive's wheel speeds from (v, ω), scaled together when one would exceed the motors' limit so
// the path's curvature is kept.

#include "firmware/core/config.hpp"
#include "firmware/core/geometry.hpp"
#include "firmware/core/hal.hpp"
#include "firmware/core/nn_pid.hpp"

namespace fw {

struct Motion {
  float v = 0.0f;      // m/s forward
  float omega = 0.0f;  // rad/s, counter-clockwise (the plant's and the IMU's sense)
};

struct WheelRpm {
  float left = 0.0f, right = 0.0f;
};

WheelRpm wheelRpm(Motion m, const DriveConfig& drive);
// `target` moved from `last` by at most the drive's acceleration limits over dt seconds: every
// command the firmware sends, state changes included, stays within them.
Motion limitRate(Motion target, Motion last, float dt, const DriveConfig& drive);

class Guidance {
 public:
  Guidance(const MissionConfig& mission, const NnPidDef& pid, const NnPidWeights& weights, CycleCounter& clock)
      : m_(mission), pid_(pid, weights), clock_(clock) {}

  // Towards `target` from the pose (pos, yaw) at up to `speed` m/s.
  Motion toward(Point target, Point pos, float yaw, float speed);
  // A new target: the PID's memory (integral, last error) starts again; its output is kept so
  // the rate limit still holds.
  void retarget() { pid_.retarget(); }
  float lastBearing() const { return bearing_; }  // rad, clockwise-positive
  const KernelCost& networkCost() const { return network_; }  // each NN-PID evaluation

 private:
  MissionConfig m_;
  NnPid pid_;
  CycleCounter& clock_;
  KernelCost network_;
  float bearing_ = 0.0f;
};

}  // namespace fw
