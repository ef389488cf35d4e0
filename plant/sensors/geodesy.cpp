#include "plant/sensors/geodesy.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "common/units.hpp"

namespace hil::sensors {

using namespace wgs84;

Eigen::Vector3d geodeticToEcef(const Geodetic& g) {
  const double lat = degToRad(g.lat_deg), lon = degToRad(g.lon_deg);
  const double n = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));  // prime vertical radius
  return {(n + g.height) * std::cos(lat) * std::cos(lon), (n + g.height) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kE2) + g.height) * std::sin(lat)};
}

Geodetic ecefToGeodetic(const Eigen::Vector3d& e) {
  const double p = std::hypot(e.x(), e.y());
  const double lon = std::atan2(e.y(), e.x());
  double lat = std::atan2(e.z(), p * (1.0 - kE2));
  double height = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double s = std::sin(lat);
    const double n = kA / std::sqrt(1.0 - kE2 * s * s);
    height = p / std::cos(lat) - n;
    lat = std::atan2(e.z(), p * (1.0 - kE2 * n / (n + height)));
  }
  return {radToDeg(lat), radToDeg(lon), height};
}

LocalTangentPlane::LocalTangentPlane(const Geodetic& origin)
    : origin_(origin), origin_ecef_(geodeticToEcef(origin)) {
  const double lat = degToRad(origin.lat_deg), lon = degToRad(origin.lon_deg);
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  ecef_to_enu_ << -so, co, 0.0,
                  -sl * co, -sl * so, cl,
                  cl * co, cl * so, sl;
}

Eigen::Vector3d LocalTangentPlane::toEnu(const Geodetic& g) const {
  return ecef_to_enu_ * (geodeticToEcef(g) - origin_ecef_);
}

Geodetic LocalTangentPlane::toGeodetic(const Eigen::Vector3d& enu) const {
  return ecefToGeodetic(origin_ecef_ + ecef_to_enu_.transpose() * enu);
}

}  // namespace hil::sensors
