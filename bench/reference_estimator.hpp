#pragma once
// The bench's own estimate of the robot's pose, made from the very sensor frames the firmware
// was sent (Observation::to_firmware, faults applied), decoded through the firmware's catalogue:
// an extended Kalman filter over [x, y, ψ, v, ω, b_g, s] — position (m, ENU), heading (rad, ENU),
// forward speed (m/s), yaw rate (rad/s), the gyro's yaw-rate bias (rad/s) and the wheels' slip
// (m/s: what the encoders' speed has beyond the ground's, so that wheels spinning against a
// wall are told from motion by the GNSS fixes) — with a
// constant-turn-rate motion model driven by the accelerometer's forward axis. The gyro, the
// encoders (forward speed and yaw rate), the magnetometer heading and the GNSS fixes are all
// measurements of that one state, so a lost sensor (an IMU dropout) is covered by the others.
// It is a yardstick for the estimator check: what a plain, well-tuned filter achieves with the
// same samples, so that budgets follow what the sensors allow rather than a fixed number.

#include <cstdint>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "common/pose.hpp"
#include "common/sim_time.hpp"
#include "firmware_iface/bench_groups_views.hpp"
#include "firmware_iface/can_frame.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/lockstep.hpp"
#include "plant/plant_def.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace hil::bench {

// What the filter must know about the sensors, from the scenario's definitions.
struct ReferenceSensors {
  sensors::Geodetic gnss_origin;  // the clearing point, where the world frame's origin is
  double gnss_sigma = 0.18;       // m per horizontal axis: white noise and wandering bias together
  SimTime gnss_latency;           // a fix describes the position this long before it arrives
  Eigen::Vector2d gnss_antenna{0.0, 0.0};  // m, the antenna in the body frame
  double heading_sigma = 0.02;    // rad: magnetometer noise and residual iron error together
  double declination = 0.0;       // rad, east positive
  double gyro_sigma = 0.001;      // rad/s per sample
  double gyro_bias_sigma = 0.001; // rad/s, the bias's spread
  double gyro_bias_tau = 300.0;   // s, its correlation time
  double gyro_range = 4.36;       // rad/s, full scale: readings there are clipped
  double metres_per_count = 0.0;  // m of wheel travel per encoder count
  double track_width = 0.30;      // m

  static ReferenceSensors from(const plant::PlantDef& plant, const sensors::SensorSuiteDef& suite);
};

class ReferenceEstimator {
 public:
  ReferenceEstimator(const ReferenceSensors& sensors, const fwif::Catalogue& catalogue);

  // The frames delivered to the firmware before SYNC(t), in delivery order, each taken at its
  // publish time; then the filter predicts to t.
  void observe(SimTime t, std::span<const fwif::TimedFrame> to_firmware);

  // True once a GNSS fix and a heading have started the filter.
  bool started() const { return started_; }
  Pose2 pose() const;  // at the last observe()

 private:
  static constexpr int kN = 7;
  enum Index : int { kX = 0, kY, kPsi, kV, kW, kB, kSlip };
  using Vec = Eigen::Matrix<double, kN, 1>;
  using Mat = Eigen::Matrix<double, kN, kN>;

  void predict(SimTime t);
  template <int M>
  void update(const Eigen::Matrix<double, M, kN>& h, const Eigen::Matrix<double, M, 1>& innovation,
              const Eigen::Matrix<double, M, M>& r);
  void onEncoders(SimTime t, double left_counts, double right_counts);
  void onGnss(double lat_deg, double lon_deg);
  void onHeading(double magnetic_heading);
  void start(const Eigen::Vector2d& position, double heading);

  ReferenceSensors s_;
  const fwif::Catalogue& catalogue_;
  sensors::LocalTangentPlane plane_;
  Vec x_ = Vec::Zero();
  Mat p_ = Mat::Identity();
  bool started_ = false;
  SimTime t_;                   // the state's time
  double accel_forward_ = 0.0;  // m/s², the latest sample
  bool gnss_valid_ = true;      // from the latest GNSS_STATUS
  double gnss_height_;          // m, from the latest GNSS_STATUS
  std::optional<Eigen::Vector2d> first_fix_;
  std::optional<double> first_heading_;
  struct Counts {
    SimTime t;
    std::int64_t left, right;
  };
  std::optional<Counts> counts_;
};

}  // namespace hil::bench
