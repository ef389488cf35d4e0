#pragma once
// GNSS latitude/longitude → local east/north metres about the clearing point. The paper
// (eqs. 10–11) uses a spherical 111.199 km per degree; here the WGS-84 meridian and prime-vertical
// radii at the origin, which over a 20 m field differ from the exact ENU projection by under a
// millimetre. Differences are taken in integer 1e-7 degrees first, so single precision suffices.

#include <cstdint>

#include "firmware/core/geometry.hpp"

namespace fw {

class LocalFrame {
 public:
  LocalFrame(std::int32_t origin_lat_e7, std::int32_t origin_lon_e7);
  Point toLocal(std::int32_t lat_e7, std::int32_t lon_e7) const;

 private:
  std::int32_t lat0_, lon0_;
  float north_per_e7_;  // m per 1e-7 degree of latitude
  float east_per_e7_;   // m per 1e-7 degree of longitude
};

}  // namespace fw
