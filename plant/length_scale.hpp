#pragma once
// Box2D is tuned for moving bodies of 0.1–10 length units, with a linear slop of 0.005 units and
// a polygon skin of 0.01 units; a 40 mm ball in metres would sit below that range and a chassis
// face would stop a centimetre short of it. The plant therefore runs Box2D at 1 unit = 0.1 m and
// converts only here, at its boundary. Masses stay in kg, times in s, angles in rad.
// (Internal to plant/: nothing outside the plant sees Box2D units.)

#include <box2d/b2_math.h>

#include <Eigen/Core>

namespace hil::plant {

inline constexpr double kUnitsPerMetre = 10.0;

inline float toB2(double metres) { return static_cast<float>(metres * kUnitsPerMetre); }
inline b2Vec2 toB2(const Eigen::Vector2d& m) { return {toB2(m.x()), toB2(m.y())}; }
inline double fromB2(float units) { return static_cast<double>(units) / kUnitsPerMetre; }
inline Eigen::Vector2d fromB2(const b2Vec2& u) { return {fromB2(u.x), fromB2(u.y)}; }
// Rotational inertia: kg·m² → kg·unit².
inline float inertiaToB2(double kg_m2) {
  return static_cast<float>(kg_m2 * kUnitsPerMetre * kUnitsPerMetre);
}

}  // namespace hil::plant
