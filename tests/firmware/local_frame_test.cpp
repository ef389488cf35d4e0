// The firmware's GNSS-to-local conversion (firmware/core/local_frame.cpp) against the bench's
// exact WGS-84 tangent plane: bench ENU → geodetic → 1e-7° integers (as GNSS_FIX carries them)
// → firmware local metres.
#include "firmware/core/local_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "firmware/core/config.hpp"
#include "plant/sensors/geodesy.hpp"

namespace {

using hil::sensors::Geodetic;
using hil::sensors::LocalTangentPlane;

struct Worst {
  double vs_point = 0.0;  // firmware against the ENU point before rounding to 1e-7°
  double vs_fix = 0.0;    // firmware against the bench's ENU of the rounded fix
  Eigen::Vector2d at{0.0, 0.0};
};

std::int32_t e7(double deg) { return static_cast<std::int32_t>(std::llround(deg * 1e7)); }

// Points on rings up to `radius` m about the origin, every 10°.
Worst sweep(std::int32_t lat0_e7, std::int32_t lon0_e7, double radius) {
  const LocalTangentPlane plane(Geodetic{lat0_e7 * 1e-7, lon0_e7 * 1e-7, 50.0});
  const fw::LocalFrame frame(lat0_e7, lon0_e7);
  Worst w;
  for (double r = 0.0; r <= radius + 1e-9; r += radius / 10.0) {
    for (int deg = 0; deg < 360; deg += 10) {
      const double a = deg * 3.14159265358979323846 / 180.0;
      const Eigen::Vector3d enu{r * std::cos(a), r * std::sin(a), 0.0};
      const Geodetic g = plane.toGeodetic(enu);
      const std::int32_t lat = e7(g.lat_deg), lon = e7(g.lon_deg);
      const Eigen::Vector3d fix = plane.toEnu(Geodetic{lat * 1e-7, lon * 1e-7, g.height});
      const fw::Point p = frame.toLocal(lat, lon);
      const double vs_point = std::hypot(p.x - enu.x(), p.y - enu.y());
      const double vs_fix = std::hypot(p.x - fix.x(), p.y - fix.y());
      if (vs_point > w.vs_point) w.at = enu.head<2>();
      w.vs_point = std::max(w.vs_point, vs_point);
      w.vs_fix = std::max(w.vs_fix, vs_fix);
    }
  }
  return w;
}

TEST(LocalFrame, AgreesWithTheBenchTangentPlaneWithinOneCentimetreUpTo50m) {
  const fw::NavigationConfig nav = fw::RobotConfig{}.nav;
  const Worst w = sweep(nav.origin_lat_e7, nav.origin_lon_e7, 50.0);
  std::cout << "[ local    ] worst error " << w.vs_point * 1000.0 << " mm at (" << w.at.x() << ", " << w.at.y()
            << "); " << w.vs_fix * 1000.0 << " mm against the rounded fix\n";
  EXPECT_LT(w.vs_point, 0.01);
  EXPECT_LT(w.vs_fix, 0.002);  // what is left once the 1e-7° rounding is taken out
}

TEST(LocalFrame, DiffersFromTheExactPlaneByUnderAMillimetreOverA20mField) {
  const fw::NavigationConfig nav = fw::RobotConfig{}.nav;
  EXPECT_LT(sweep(nav.origin_lat_e7, nav.origin_lon_e7, 20.0).vs_fix, 0.001);
}

// Longitudes wrap at ±180°: a point just east of the antimeridian is a few metres east.
// Known firmware bug (reported, left failing): toLocal wraps modulo 2^32, not 360°.
TEST(LocalFrame, SubtractsLongitudesAcrossTheAntimeridian) {
  const std::int32_t lat0 = e7(41.9), lon0 = e7(179.99999), lon1 = e7(-179.99999);
  const LocalTangentPlane plane(Geodetic{41.9, 179.99999, 0.0});
  const Eigen::Vector3d expect = plane.toEnu(Geodetic{41.9, -179.99999, 0.0});  // ≈ 1.66 m east
  ASSERT_NEAR(expect.x(), 1.66, 0.01);
  const fw::Point p = fw::LocalFrame(lat0, lon0).toLocal(lat0, lon1);
  EXPECT_NEAR(p.x, expect.x(), 0.01) << "origin lon 179.99999°, point lon −179.99999°";
  EXPECT_NEAR(p.y, expect.y(), 0.01);
  const fw::Point back = fw::LocalFrame(lat0, lon1).toLocal(lat0, lon0);
  EXPECT_NEAR(back.x, -expect.x(), 0.01) << "origin lon −179.99999°, point lon 179.99999°";
  // The whole 50 m sweep about an origin 0.8 m west of the antimeridian.
  const Worst w = sweep(lat0, lon0, 50.0);
  EXPECT_LT(w.vs_point, 0.01) << "worst at (" << w.at.x() << ", " << w.at.y() << ")";
}

}  // namespace
