#include "plant/sensors/geodesy.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/units.hpp"

namespace hil::sensors {
namespace {

TEST(Geodesy, EcefOfKnownPointsMatchesTheEllipsoid) {
  const Eigen::Vector3d equator = geodeticToEcef({0.0, 0.0, 0.0});
  EXPECT_NEAR(equator.x(), wgs84::kA, 1e-6);
  EXPECT_NEAR(equator.y(), 0.0, 1e-6);
  const Eigen::Vector3d pole = geodeticToEcef({90.0, 0.0, 0.0});
  EXPECT_NEAR(pole.z(), wgs84::kA * (1.0 - wgs84::kF), 1e-6);  // semi-minor axis 6356752.314 m
  EXPECT_NEAR(pole.z(), 6356752.314, 1e-3);
}

TEST(Geodesy, RoundTripEnuToLatLonToEnuIsBelowAMillimetreOverAKilometre) {
  const LocalTangentPlane plane({41.9, 123.4, 50.0});
  double worst = 0.0;
  for (double e = -1000.0; e <= 1000.0; e += 125.0)
    for (double n = -1000.0; n <= 1000.0; n += 125.0)
      for (double u : {-30.0, 0.0, 120.0}) {
        const Eigen::Vector3d enu{e, n, u};
        worst = std::max(worst, (plane.toEnu(plane.toGeodetic(enu)) - enu).norm());
      }
  EXPECT_LT(worst, 1e-3);
}

TEST(Geodesy, NorthIsNorthAndEastIsEast) {
  const LocalTangentPlane plane({41.9, 123.4, 50.0});
  const Geodetic north = plane.toGeodetic({0.0, 100.0, 0.0});
  const Geodetic east = plane.toGeodetic({100.0, 0.0, 0.0});
  EXPECT_GT(north.lat_deg, 41.9);
  EXPECT_NEAR(north.lon_deg, 123.4, 1e-9);
  EXPECT_GT(east.lon_deg, 123.4);
  // 100 m of latitude at 41.9° on WGS-84 (meridian radius ≈ 6 363 938 m).
  EXPECT_NEAR((north.lat_deg - 41.9) * kPi / 180.0 * 6363938.0, 100.0, 0.01);
}

// The paper's eqs. 10–11 (spherical Earth, 111.199 km per degree) against the WGS-84 plane.
TEST(Geodesy, PapersEquations10And11AgreeOverTheField) {
  const LocalTangentPlane plane({41.9, 123.4, 50.0});
  const double r_earth = 6371000.0;  // the sphere behind 111.199 km/deg
  for (const Eigen::Vector2d& p : {Eigen::Vector2d{3.0, 4.0}, Eigen::Vector2d{-4.4, -4.65},
                                  Eigen::Vector2d{4.43, -0.74}, Eigen::Vector2d{0.33, 2.23}}) {
    const Geodetic g = plane.toGeodetic({p.x(), p.y(), 0.0});
    const double x1 = degToRad(41.9), x2 = degToRad(g.lat_deg);
    const double y1 = degToRad(123.4), y2 = degToRad(g.lon_deg);
    const double m = 1 - std::cos(x1 - x2) + std::cos(x1) * std::cos(x2) * (1 - std::cos(y2 - y1));
    const double delta = 2 * r_earth * std::asin(std::sqrt(2 * m) / 2);               // eq. 10
    const double north = 111199.0 * std::abs(g.lat_deg - 41.9);                       // eq. 11
    const double east = std::sqrt(std::max(0.0, delta * delta - north * north));
    EXPECT_NEAR(delta / p.norm(), 1.0, 0.005) << p.transpose();
    EXPECT_NEAR(north, std::abs(p.y()), 0.005 * p.norm());
    EXPECT_NEAR(east, std::abs(p.x()), 0.005 * p.norm());
  }
}

}  // namespace
}  // namespace hil::sensors
