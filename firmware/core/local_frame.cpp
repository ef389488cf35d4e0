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
  // Wrapping subtraction: correct for any two points closer than 214° of longitude.
  const auto dlat = static_cast<std::int32_t>(static_cast<std::uint32_t>(lat_e7) - static_cast<std::uint32_t>(lat0_));
  const auto dlon = static_cast<std::int32_t>(static_cast<std::uint32_t>(lon_e7) - static_cast<std::uint32_t>(lon0_));
  return {static_cast<float>(dlon) * east_per_e7_, static_cast<float>(dlat) * north_per_e7_};
}

}  // namespace fw
