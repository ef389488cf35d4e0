#pragma once
// A wheel motor under its driver's speed loop: the wheel speed follows the target with a
// first-order lag, limited in acceleration and speed. The driver clamps targets to its limit.

#include <string>

#include "common/sim_time.hpp"

namespace hil::plant {

struct WheelMotorDef {
  double max_speed_rpm = 200.0;        // wheel rpm; a 12 V geared DC motor (JGB37-520 class, ≈200 rpm)
  double max_accel_rpm_per_s = 600.0;  // wheel rpm/s the driver's ramp allows (0 → max in 0.33 s, ≈3 m/s²)
  double time_constant = 0.05;         // s, closed speed loop of a small DC-motor driver

  // The keys of `plant.motor` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("max_speed_rpm", max_speed_rpm, "rpm", "wheel speed the driver allows");
    a.field("max_accel_rpm_per_s", max_accel_rpm_per_s, "rpm/s", "the driver's ramp");
    a.field("time_constant", time_constant, "s", "closed speed loop of the driver");
  }

  void validate(const std::string& at = "motor") const;
};

class WheelMotor {
 public:
  explicit WheelMotor(const WheelMotorDef& def);

  // Advances the wheel speed by dt towards `target` (rad/s).
  void step(double target, SimTime dt);

  double speed() const { return speed_; }    // rad/s
  double angle() const { return angle_; }    // rad, cumulative
  double target() const { return target_; }  // rad/s, after the driver's clamp

 private:
  double max_speed_;  // rad/s
  double max_accel_;  // rad/s²
  double tau_;        // s
  double speed_ = 0.0;
  double angle_ = 0.0;
  double target_ = 0.0;
};

}  // namespace hil::plant
