#pragma once
// Unit conversions and physical constants. Everything inside hilbench is SI (m, s, kg, rad)
// unless a name says otherwise (rpm, deg); conversions happen only at the edges.

#include <cmath>
#include <numbers>

namespace hil {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kStandardGravity = 9.80665;  // m/s²

constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }
constexpr double rpmToRadPerSec(double rpm) { return rpm * 2.0 * kPi / 60.0; }
constexpr double radPerSecToRpm(double w) { return w * 60.0 / (2.0 * kPi); }
constexpr double mmToM(double mm) { return mm * 1e-3; }

// Wraps an angle to [-pi, pi].
inline double wrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace hil
