#pragma once
// BeiDou GNSS receiver: the robot's position as latitude/longitude about a geodetic origin
// (the clearing point), with white noise and a slowly wandering bias per axis, at its fix
// rate and latency, with a fix quality, satellite count and HDOP as NMEA GGA reports them.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/random.hpp"
#include "plant/sensors/gauss_markov.hpp"
#include "plant/sensors/geodesy.hpp"
#include "plant/sensors/sample_stamp.hpp"
#include "plant/sensors/schedule.hpp"
#include "plant/truth.hpp"

namespace hil::sensors {

// NMEA GGA fix-quality codes.
enum class FixQuality : std::uint8_t { NoFix = 0, Single = 1, Dgps = 2, RtkFixed = 4, RtkFloat = 5 };

// The NMEA 0183 sentences a GNSS can be asked for (`nmea_sentences`; bench/nmea.hpp writes them).
inline constexpr std::string_view kNmeaSentenceNames[] = {"GGA", "RMC", "VTG"};

struct GnssDef {
  RateDef rate{.rate_hz = 10.0, .latency = SimTime::ms(80)};  // 10 Hz fixes, ~80 ms to the UART
  Geodetic origin{41.9, 123.4, 50.0};  // the clearing point: a field in Shenyang (the paper's site)
  // Horizontal errors per axis. The paper's Kalman-fused position error (mean 5.79 cm, Table 9)
  // needs a receiver this steady over a run; a consumer single-point module (CEP ≈ 2 m) is closer
  // to noise 0.3 m with a 1.5 m bias.
  double noise = 0.10;          // m, white, per horizontal axis
  double bias_sigma = 0.15;     // m, Gauss–Markov bias, per horizontal axis
  double bias_tau = 60.0;       // s, bias correlation time
  double vertical_noise = 0.2;  // m
  Eigen::Vector2d antenna_offset{0.0, 0.0};  // m, antenna in the body frame
  FixQuality quality = FixQuality::Dgps;     // SBAS-corrected
  int satellites = 14;          // typical open-sky BeiDou + GPS count
  double hdop = 0.9;
  // The same fixes as NMEA 0183 on a serial port, beside GNSS_FIX on the CAN link or instead of
  // it (bench/nmea_output.hpp).
  std::string nmea_port;                                  // "": none; "pty": a new pseudo-terminal; else a device
  std::vector<std::string> nmea_sentences{"GGA", "RMC", "VTG"};  // each fix as these, in this order
  int nmea_baud = 115200;                                 // the device's rate (a pty has none)
  bool nmea_only = false;                                 // GNSS on NMEA alone: no GNSS_STATUS/GNSS_FIX on the link
  double nmea_velocity_noise = 0.05;                      // m/s, σ per horizontal axis of the reported velocity

  // The keys of `sensors.gnss` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    rate.describe(a);
    a.field("noise", noise, "m", "white, per horizontal axis");
    a.field("bias_sigma", bias_sigma, "m", "Gauss–Markov bias, per horizontal axis");
    a.field("bias_tau", bias_tau, "s", "bias correlation time");
    a.pair("origin", origin.lat_deg, origin.lon_deg, "deg", "the clearing point, [latitude, longitude]");
    a.field("nmea_port", nmea_port, "", "NMEA 0183 output beside the CAN link: \"pty\" (a new pseudo-terminal) or a serial device; empty: none");
    a.field("nmea_sentences", nmea_sentences, "", "the sentences sent for each fix: GGA, RMC, VTG");
    a.field("nmea_baud", nmea_baud, "baud", "the serial device's rate");
    a.field("nmea_only", nmea_only, "", "true: GNSS on NMEA alone, no GNSS_STATUS or GNSS_FIX on the link (a board reading its GNSS on a UART)");
    a.field("nmea_velocity_noise", nmea_velocity_noise, "m/s", "white, per horizontal axis, on the speed and course the sentences report");
  }

  void validate(const std::string& at = "gnss") const;
};

struct GnssFix {
  SampleStamp stamp;
  Geodetic position;
  FixQuality quality = FixQuality::NoFix;
  int satellites = 0;
  double hdop = 0.0;
};

class Gnss {
 public:
  explicit Gnss(const GnssDef& def);
  GnssFix sample(const plant::Truth& truth, SimTime t, Rng& rng);
  const LocalTangentPlane& plane() const { return plane_; }
  const GnssDef& def() const { return def_; }

 private:
  GnssDef def_;
  LocalTangentPlane plane_;
  GaussMarkov bias_east_, bias_north_;
  bool started_ = false;
  SimTime last_;
  int satellites_;
  std::uint32_t seq_ = 0;
};

}  // namespace hil::sensors
