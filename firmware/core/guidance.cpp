#include "firmware/core/guidance.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace fw {

WheelRpm wheelRpm(Motion m, const DriveConfig& drive) {
  const float half = 0.5f * drive.track_width;
  const float to_rpm = 60.0f / (2.0f * kPi * drive.wheel_radius);
  WheelRpm w{(m.v - m.omega * half) * to_rpm, (m.v + m.omega * half) * to_rpm};
  const float peak = std::fmax(std::fabs(w.left), std::fabs(w.right));
  if (peak > drive.max_wheel_rpm) {
    const float k = drive.max_wheel_rpm / peak;
    w.left *= k;
    w.right *= k;
  }
  return w;
}

Motion limitRate(Motion target, Motion last, float dt, const DriveConfig& drive) {
  const auto step = [](float to, float from, float max) { return to > from + max ? from + max : (to < from - max ? from - max : to); };
  return {step(target.v, last.v, drive.max_accel * dt), step(target.omega, last.omega, drive.max_yaw_accel * dt)};
}

Motion Guidance::toward(Point target, Point pos, float yaw, float speed) {
  const Point r = toRobotFrame(target, pos, yaw);
  bearing_ = paperBearing(r.x, r.y);
  // The controller's ω is clockwise-positive like the bearing (eq. 5); the plant's is not.
  const std::uint32_t start = clock_.cycles();
  const float omega_cw = pid_.update(bearing_);
  network_.add(clock_.cycles() - start);
  const float range = std::hypot(r.x, r.y);
  float v = range < m_.approach_distance ? m_.approach_speed : speed;
  if (v > speed) v = speed;
  // Far off the nose, mostly turn: full speed within 30°, a crawl beyond 90°.
  const float off = std::fabs(bearing_);
  const float k = off < 0.5236f ? 1.0f : (off > 1.5708f ? 0.2f : 1.0f - 0.8f * (off - 0.5236f) / 1.0472f);
  return {v * k, -omega_cw};
}

}  // namespace fw
