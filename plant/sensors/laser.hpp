#pragma once
// A storage-track laser rangefinder (a small time-of-flight ranger, VL53L0X class): the true
// range along the track with noise, at its timing budget's rate; beyond its range, or when the
// return is lost, it reports out of range instead of a distance.

#include <cstdint>
#include <string>

#include "common/random.hpp"
#include "plant/sensors/sample_stamp.hpp"
#include "plant/sensors/schedule.hpp"
#include "plant/truth.hpp"

namespace hil::sensors {

enum class TrackLaser : std::uint8_t { Start, End };

struct LaserDef {
  RateDef rate{.rate_hz = 50.0, .latency = SimTime::ms(20)};  // 20 ms timing budget
  double noise = 0.002;         // m, standard deviation at short range
  double noise_per_m = 0.01;    // extra standard deviation per metre of range
  double max_range = 1.2;       // m, indoor default mode
  double dropout_prob = 0.002;  // chance a reading comes back out of range (lost return)

  // The keys of `sensors.start_laser` and `sensors.end_laser` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    rate.describe(a);
    a.field("noise", noise, "m", "standard deviation at short range");
    a.field("dropout_prob", dropout_prob, "", "chance a reading comes back out of range");
  }

  void validate(const std::string& at = "laser") const;
};

enum class RangeStatus : std::uint8_t { Valid, OutOfRange };

struct LaserSample {
  SampleStamp stamp;
  TrackLaser which = TrackLaser::Start;
  RangeStatus status = RangeStatus::Valid;
  double range = 0.0;  // m; max_range when out of range
};

class Laser {
 public:
  Laser(const LaserDef& def, TrackLaser which) : def_(def), which_(which) { def.validate(); }
  LaserSample sample(const plant::Truth& truth, SimTime t, Rng& rng);
  const LaserDef& def() const { return def_; }

 private:
  LaserDef def_;
  TrackLaser which_;
  std::uint32_t seq_ = 0;
};

}  // namespace hil::sensors
