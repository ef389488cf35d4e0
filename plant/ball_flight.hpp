#pragma once
// Flight of a served ball: a point mass under gravity and quadratic air drag (the flight model
// of the background paper 003, eqs. 12–14, without spin), from the launch point until its
// lowest point reaches the floor.

#include <string>

#include <Eigen/Core>

#include "common/sim_time.hpp"

namespace hil::plant {

struct FlightDef {
  double drag_coefficient = 0.5;  // Cd of a smooth sphere at Re ≈ 10⁴
  double air_density = 1.2;       // kg/m³, indoor air at 20 °C
  double landing_retention = 0.5; // share of the horizontal speed left after the first bounce

  void validate(const std::string& at = "flight") const;
};

struct Landing {
  Eigen::Vector2d point{0.0, 0.0};     // m, where it touches the floor
  Eigen::Vector2d velocity{0.0, 0.0};  // m/s, horizontal, after the first bounce
  SimTime flight_time;
};

// p0: launch point (x, y, height), v0: launch velocity (m/s), both world frame.
Landing simulateFlight(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const FlightDef& def,
                       double ball_radius, double ball_mass);

}  // namespace hil::plant
