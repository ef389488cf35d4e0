#include "plant/ball_flight.hpp"

#include "common/error.hpp"
#include "common/units.hpp"

namespace hil::plant {

void FlightDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(drag_coefficient >= 0.0, "drag_coefficient", "must be >= 0", drag_coefficient);
  v.check(air_density >= 0.0, "air_density", "must be >= 0", air_density);
  v.check(landing_retention >= 0.0 && landing_retention <= 1.0, "landing_retention", "must be in [0, 1]",
          landing_retention);
}

Landing simulateFlight(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const FlightDef& def,
                       double ball_radius, double ball_mass) {
  const double area = kPi * ball_radius * ball_radius;
  const double k = 0.5 * def.air_density * def.drag_coefficient * area / ball_mass;  // 1/m
  const double h = 1e-4;  // s, integration step: landing point to well under a millimetre
  const Eigen::Vector3d g{0.0, 0.0, -kStandardGravity};
  Eigen::Vector3d p = p0, v = v0;
  double t = 0.0;
  while (t < 60.0) {
    const Eigen::Vector3d a = g - k * v.norm() * v;
    const Eigen::Vector3d v_next = v + h * a;  // semi-implicit Euler
    const Eigen::Vector3d p_next = p + h * v_next;
    if (p_next.z() <= ball_radius) {
      const double f = (p.z() - ball_radius) / (p.z() - p_next.z());  // crossing within the step
      const Eigen::Vector3d touch = p + f * (p_next - p);
      const Eigen::Vector3d v_touch = v + f * (v_next - v);
      return {touch.head<2>(), def.landing_retention * v_touch.head<2>(), SimTime::seconds(t + f * h)};
    }
    p = p_next;
    v = v_next;
    t += h;
  }
  return {p.head<2>(), Eigen::Vector2d::Zero(), SimTime::seconds(t)};
}

}  // namespace hil::plant
