#include "plant/motor.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/units.hpp"

namespace hil::plant {

void WheelMotorDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_speed_rpm > 0.0 && max_speed_rpm <= 10000.0, "max_speed_rpm", "must be in (0, 10000]",
          max_speed_rpm);
  v.check(max_accel_rpm_per_s > 0.0, "max_accel_rpm_per_s", "must be > 0", max_accel_rpm_per_s);
  v.check(time_constant > 0.0 && time_constant <= 10.0, "time_constant", "must be in (0, 10] s",
          time_constant);
}

WheelMotor::WheelMotor(const WheelMotorDef& def)
    : max_speed_(rpmToRadPerSec(def.max_speed_rpm)),
      max_accel_(rpmToRadPerSec(def.max_accel_rpm_per_s)),
      tau_(def.time_constant) {}

void WheelMotor::step(double target, SimTime dt) {
  const double h = dt.toSeconds();
  target_ = std::isfinite(target) ? std::clamp(target, -max_speed_, max_speed_) : 0.0;
  // Exact solution of the first-order lag over h, then the driver's ramp limit.
  const double lagged = target_ + (speed_ - target_) * std::exp(-h / tau_);
  const double max_change = max_accel_ * h;
  const double next = speed_ + std::clamp(lagged - speed_, -max_change, max_change);
  angle_ += 0.5 * (speed_ + next) * h;
  speed_ = next;
}

}  // namespace hil::plant
