#pragma once
// WGS-84 geodesy: geodetic (lat, lon, height) ↔ ECEF ↔ a local East-North-Up tangent plane about
// a geodetic origin (the clearing point). The plant's world frame is this ENU plane.

#include <Eigen/Core>

namespace hil::sensors {

struct Geodetic {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height = 0.0;  // m above the ellipsoid
};

namespace wgs84 {
inline constexpr double kA = 6378137.0;                  // semi-major axis, m
inline constexpr double kF = 1.0 / 298.257223563;        // flattening
inline constexpr double kE2 = kF * (2.0 - kF);           // first eccentricity squared
}  // namespace wgs84

Eigen::Vector3d geodeticToEcef(const Geodetic& g);
// Fixed-point iteration on the latitude (5 rounds, from the spherical guess): below 1e-9 m
// anywhere near the Earth's surface.
Geodetic ecefToGeodetic(const Eigen::Vector3d& ecef);

class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const Geodetic& origin);

  Eigen::Vector3d toEnu(const Geodetic& g) const;
  Geodetic toGeodetic(const Eigen::Vector3d& enu) const;
  const Geodetic& origin() const { return origin_; }

 private:
  Geodetic origin_;
  Eigen::Vector3d origin_ecef_;
  Eigen::Matrix3d ecef_to_enu_;
};

}  // namespace hil::sensors
