#include "bench/nmea.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>

namespace hil::bench {
namespace {

constexpr double kKnotsPerMps = 3600.0 / 1852.0;
constexpr double kKmhPerMps = 3.6;

// "ddmm.mmmmm,N" or "dddmm.mmmmm,E": degrees and decimal minutes, 5 decimals (≈ 2 cm).
std::string angle(double deg, int degree_digits, char positive, char negative) {
  const double a = std::fabs(deg);
  int whole = static_cast<int>(a);
  double minutes = (a - whole) * 60.0;
  if (minutes >= 59.999995) {  // would print as 60.00000
    ++whole;
    minutes = 0.0;
  }
  char b[32];
  std::snprintf(b, sizeof b, "%0*d%08.5f,%c", degree_digits, whole, minutes, deg < 0.0 ? negative : positive);
  return b;
}

std::tm utc(SimTime t, int& centiseconds) {
  const std::int64_t cs = kNmeaEpochUnixS * 100 + t.count() / 10'000;
  centiseconds = static_cast<int>(cs % 100);
  const std::time_t s = static_cast<std::time_t>(cs / 100);
  std::tm tm{};
  gmtime_r(&s, &tm);
  return tm;
}

std::string timeOfDay(SimTime t) {
  int cs = 0;
  const std::tm tm = utc(t, cs);
  char b[48];
  std::snprintf(b, sizeof b, "%02d%02d%02d.%02d", tm.tm_hour, tm.tm_min, tm.tm_sec, cs);
  return b;
}

std::string date(SimTime t) {
  int cs = 0;
  const std::tm tm = utc(t, cs);
  char b[40];
  std::snprintf(b, sizeof b, "%02d%02d%02d", tm.tm_mday, tm.tm_mon + 1, tm.tm_year % 100);
  return b;
}

// NMEA 2.3's mode indicator: A autonomous, D differential (DGPS and RTK), N not valid.
char mode(int quality) { return quality == 0 ? 'N' : (quality == 1 ? 'A' : 'D'); }

std::string gga(const NmeaFix& f) {
  char b[64];
  std::snprintf(b, sizeof b, ",%d,%02d,%.1f,%.1f,M,0.0,M,,", f.quality, f.satellites, f.hdop, f.height_m);
  return "GNGGA," + timeOfDay(f.t) + "," + angle(f.lat_deg, 2, 'N', 'S') + "," + angle(f.lon_deg, 3, 'E', 'W') + b;
}

std::string rmc(const NmeaFix& f) {
  char b[48];
  std::snprintf(b, sizeof b, ",%.2f,%.1f,", f.speed_mps * kKnotsPerMps, f.course_deg);
  return "GNRMC," + timeOfDay(f.t) + (f.quality == 0 ? ",V," : ",A,") + angle(f.lat_deg, 2, 'N', 'S') + "," +
         angle(f.lon_deg, 3, 'E', 'W') + b + date(f.t) + ",,," + mode(f.quality);
}

std::string vtg(const NmeaFix& f) {
  char b[80];
  std::snprintf(b, sizeof b, "GNVTG,%.1f,T,,M,%.2f,N,%.2f,K,%c", f.course_deg, f.speed_mps * kKnotsPerMps, f.speed_mps * kKmhPerMps,
                mode(f.quality));
  return b;
}

}  // namespace

std::optional<NmeaSentence> nmeaSentenceNamed(std::string_view name) {
  for (std::size_t i = 0; i < std::size(sensors::kNmeaSentenceNames); ++i)
    if (sensors::kNmeaSentenceNames[i] == name) return static_cast<NmeaSentence>(i);
  return std::nullopt;
}

std::uint8_t nmeaChecksum(std::string_view body) {
  std::uint8_t x = 0;
  for (const char c : body) x = static_cast<std::uint8_t>(x ^ static_cast<std::uint8_t>(c));
  return x;
}

std::string nmeaSentence(NmeaSentence which, const NmeaFix& fix) {
  const std::string body = which == NmeaSentence::Gga ? gga(fix) : (which == NmeaSentence::Rmc ? rmc(fix) : vtg(fix));
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", nmeaChecksum(body));
  return "$" + body + tail;
}

}  // namespace hil::bench
