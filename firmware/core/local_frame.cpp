#include "firmware/core/local_frame.hpp"

#include <cmath>

namespace fw {

LocalFrame::LocalFrame(std::int32_t origin_lat_e7, std::int32_t origin_lon_e7)
    : lat0_(origin_lat_e7), lon0_(origin_lon_e7) {
  constexpr float kA = 6378137.0f;             // WGS-84 semi-major axis, m
  constexpr float kE2 = 6.69437999014e-3f;     // first eccentricity squared
  constexpr float kRadPerE7 = 3.14159265358979f / 180.0f * 1e-7f;
  const float lat = static_cast<float>(origin_lat_e7) * kRadPerE7;
  const float s = std::sin(lat);
  const float w = 1.0f - kE2 * s * s;
  const float meridian = kA * (1.0f - kE2) / (w * std::sqrt(w));
  const float prime_vertical = kA / std::sqrt(w);
  north_per_e7_ = meridian * kRadPerE7;
  east_per_e7_ = prime_vertical * std::cos(lat) * kRadPerE7;
}

Point LocalFrame::toLocal(std::int32_t lat_e7, std::int32_t lon_e7) const {
  // In 64 bits, longitude reduced into ±180° so a field across the antimeridian still works.
  constexpr std::int64_t kHalfTurn = 1800000000;  // 180° in 1e-7 degree
  const std::int64_t dlat = static_cast<std::int64_t>(lat_e7) - lat0_;
  std::int64_t dlon = static_cast<std::int64_t>(lon_e7) - lon0_;
  if (dlon >= kHalfTurn) dlon -= 2 * kHalfTurn;
  if (dlon < -kHalfTurn) dlon += 2 * kHalfTurn;
  return {static_cast<float>(dlon) * east_per_e7_, static_cast<float>(dlat) * north_per_e7_};
}

}  // namespace fw
