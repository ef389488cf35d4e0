#include "plant/ball_flight.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/units.hpp"

namespace hil::plant {
namespace {

TEST(BallFlight, WithoutDragFollowsTheProjectileParabola) {
  FlightDef def;
  def.drag_coefficient = 0.0;
  const double r = 0.02, h = 0.3, v = 2.5, el = degToRad(60.0);
  const Landing land = simulateFlight({0, 0, h}, {v * std::cos(el), 0, v * std::sin(el)}, def, r, 0.0027);
  const double vz = v * std::sin(el), g = kStandardGravity;
  const double t = (vz + std::sqrt(vz * vz + 2 * g * (h - r))) / g;
  EXPECT_NEAR(land.flight_time.toSeconds(), t, 1e-3);
  EXPECT_NEAR(land.point.x(), v * std::cos(el) * t, 1e-3);
  EXPECT_NEAR(land.point.y(), 0.0, 1e-12);
  EXPECT_NEAR(land.velocity.x(), def.landing_retention * v * std::cos(el), 1e-9);
}

TEST(BallFlight, AirDragShortensTheFlight) {
  const double v = 6.0, el = degToRad(45.0);
  FlightDef vacuum;
  vacuum.drag_coefficient = 0.0;
  const Eigen::Vector3d v0{v * std::cos(el), v * std::sin(el) * 0.0, v * std::sin(el)};
  const Landing with_air = simulateFlight({0, 0, 0.3}, v0, FlightDef{}, 0.02, 0.0027);
  const Landing without = simulateFlight({0, 0, 0.3}, v0, vacuum, 0.02, 0.0027);
  EXPECT_LT(with_air.point.x(), 0.9 * without.point.x());
  EXPECT_GT(with_air.point.x(), 0.5 * without.point.x());
}

}  // namespace
}  // namespace hil::plant
