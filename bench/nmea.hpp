#pragma once
// NMEA 0183 sentences from one GNSS fix, as a receiver on a UART sends them: GGA (position,
// fix quality, satellites, HDOP, height), RMC (position, speed, course and date) and VTG
// (course and speed over ground), each "$GN…*hh\r\n" with its XOR checksum. "GN": the fix
// combines BeiDou and GPS. Time is simulated time after kNmeaEpochUnixS, the bench's UTC day.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "common/sim_time.hpp"
#include "plant/sensors/gnss.hpp"

namespace hil::bench {

inline constexpr std::int64_t kNmeaEpochUnixS = 1777622400;  // 2026-05-01 08:00:00 UTC at t = 0

// In the order of sensors::kNmeaSentenceNames, the names a scenario gives them by.
enum class NmeaSentence : std::uint8_t { Gga, Rmc, Vtg };
static_assert(std::size(sensors::kNmeaSentenceNames) == 3);
std::optional<NmeaSentence> nmeaSentenceNamed(std::string_view name);  // "GGA", "RMC", "VTG"

struct NmeaFix {
  SimTime t;                // when the fix was valid
  double lat_deg = 0.0;     // deg, north positive
  double lon_deg = 0.0;     // deg, east positive
  double height_m = 0.0;    // m above the ellipsoid (GGA gives it as altitude, geoid separation 0)
  int quality = 0;          // GGA fix quality (0 no fix, 1 single, 2 DGPS, 4 RTK fixed, 5 RTK float)
  int satellites = 0;
  double hdop = 0.0;
  double speed_mps = 0.0;   // m/s over ground
  double course_deg = 0.0;  // deg clockwise from true north, [0, 360)
};

// The XOR of every character between '$' and '*'.
std::uint8_t nmeaChecksum(std::string_view body);
// One sentence, "$" + body + "*hh\r\n".
std::string nmeaSentence(NmeaSentence which, const NmeaFix& fix);

}  // namespace hil::bench
