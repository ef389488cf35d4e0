#pragma once
// IMU: 3-axis accelerometer and gyroscope in the body frame (x forward, y left, z up) plus a
// magnetometer heading. White noise, wandering biases (Gauss–Markov), full-scale saturation.
// The accelerometer measures specific force: at rest it reads +g on z and ≈ 0 horizontally.

#include <string>

#include <Eigen/Core>

#include "common/random.hpp"
#include "common/units.hpp"
#include "plant/sensors/gauss_markov.hpp"
#include "plant/sensors/sample_stamp.hpp"
#include "plant/sensors/schedule.hpp"
#include "plant/truth.hpp"

namespace hil::sensors {

struct ImuDef {
  RateDef rate{.rate_hz = 200.0, .latency = SimTime::ms(2)};  // the paper's Δt = 5 ms; DLPF group delay
  double accel_noise = 0.04;        // m/s² per sample: MPU-6050 class, 400 µg/√Hz over a 100 Hz band
  double accel_bias_sigma = 0.05;   // m/s², residual bias after calibration
  double accel_bias_tau = 300.0;    // s, bias correlation time
  double gyro_noise = 0.001;        // rad/s per sample: 0.005 °/s/√Hz over a 100 Hz band
  double gyro_bias_sigma = 0.001;   // rad/s (≈ 0.06 °/s) after the start-up calibration
  double gyro_bias_tau = 300.0;     // s
  double accel_range = 2.0 * kStandardGravity;  // m/s², ±2 g full scale
  double gyro_range = degToRad(250.0);          // rad/s, ±250 °/s full scale
  double heading_noise = degToRad(1.0);         // rad, magnetometer heading after tilt compensation
  double heading_bias = degToRad(0.5);          // rad, residual hard/soft-iron error
  double declination = degToRad(-9.6);          // rad, east positive; Shenyang ≈ 9.6° W (WMM)

  // The keys of `sensors.imu` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    rate.describe(a);
    a.field("accel_noise", accel_noise, "m/s²", "per sample");
    a.field("gyro_noise", gyro_noise, "rad/s", "per sample");
    a.field("gyro_bias_sigma", gyro_bias_sigma, "rad/s", "after the start-up calibration");
    a.field("heading_noise", heading_noise, "rad", "magnetometer heading");
    a.degrees("declination_deg", declination, "magnetic declination, east positive");
  }

  void validate(const std::string& at = "imu") const;
};

struct ImuSample {
  SampleStamp stamp;
  Eigen::Vector3d accel{0.0, 0.0, 0.0};  // m/s², specific force, body frame
  Eigen::Vector3d gyro{0.0, 0.0, 0.0};   // rad/s, body frame (z: counter-clockwise yaw rate)
  double heading = 0.0;                  // rad in [0, 2π), clockwise from magnetic north
};

// Compass heading (clockwise from magnetic north) of a world-frame ENU yaw.
double magneticHeading(double enu_yaw, double declination);

class Imu {
 public:
  explicit Imu(const ImuDef& def);
  ImuSample sample(const plant::Truth& truth, SimTime t, Rng& rng);
  const ImuDef& def() const { return def_; }

 private:
  ImuDef def_;
  GaussMarkov accel_bias_[3];
  GaussMarkov gyro_bias_[3];
  bool started_ = false;
  SimTime last_;
  std::uint32_t seq_ = 0;
};

}  // namespace hil::sensors
