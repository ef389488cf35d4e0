#pragma once
// Angle helpers and the paper's bearing formulas. Conventions: headings are ENU yaw
// (counter-clockwise from east, radians); the paper's robot frame (eqs. 6–7) has y forward and
// x to the right, and its bearings are clockwise-positive, as is its angular rate ω_a (eq. 5).

#include <cmath>

#include "firmware/core/geometry.hpp"

namespace fw {

inline constexpr float kPi = 3.14159265358979f;

// a wrapped into [−π, π).
inline float wrapPi(float a) {
  a = std::fmod(a + kPi, 2.0f * kPi);
  if (a < 0.0f) a += 2.0f * kPi;
  return a - kPi;
}

// Eq. 3: the bearing of a point x pixels right of the image centre line, for a camera whose
// half field of view θ_max spans x_max pixels (x from an undistorted image).
inline float cameraBearing(float x, float theta_max, float x_max) {
  return std::atan(x * std::tan(theta_max) / x_max);
}

// Eq. 6 for a robot at `robot` with ENU heading `yaw`: the point `p` in the paper's robot frame
// (x right, y forward).
inline Point toRobotFrame(Point p, Point robot, float yaw) {
  const float dx = p.x - robot.x, dy = p.y - robot.y;
  const float c = std::cos(yaw), s = std::sin(yaw);
  return {s * dx - c * dy, c * dx + s * dy};
}

// Eq. 7: the bearing (clockwise-positive, in (−π, π]) of a robot-frame point (x right,
// y forward), case by case as the paper writes it.
inline float paperBearing(float x, float y) {
  if (y > 0.0f) return std::atan(x / y);
  if (y < 0.0f) return x == 0.0f ? kPi : (kPi - std::atan(std::fabs(x / y))) * (x > 0.0f ? 1.0f : -1.0f);
  return x == 0.0f ? 0.0f : 0.5f * kPi * (x > 0.0f ? 1.0f : -1.0f);
}

}  // namespace fw
