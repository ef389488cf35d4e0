#pragma once
// The robot's pose from its sensors, as the paper fuses them: per world axis one linear Kalman
// filter [s, v] (axis_kalman.hpp) driven by the IMU acceleration projected by the heading and
// corrected by the GNSS position (in metres about the clearing point) and by the encoder speed
// projected by the heading; the heading itself from gyro + magnetometer (heading_filter.hpp).
// Measurements are latched as they arrive and used by the next 5 ms cycle. While standing still
// at start-up the estimator calibrates: it averages the fixes, the magnetic heading and the
// gyro (its bias) and starts the filters from those averages.

#include <cstdint>

#include "firmware/core/axis_kalman.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/geometry.hpp"
#include "firmware/core/heading_filter.hpp"
#include "firmware/core/local_frame.hpp"

namespace fw {

class PoseEstimator {
 public:
  PoseEstimator(const NavigationConfig& nav, const DriveConfig& drive);

  void onGyro(float yaw_rate, std::uint64_t now_us) {  // rad/s, counter-clockwise
    gyro_z_ = yaw_rate;
    imu_us_ = now_us;
    have_imu_ = true;
  }
  void onAccel(float forward, float left) { accel_fwd_ = forward; accel_left_ = left; }  // m/s²
  void onEncoders(std::int32_t left, std::int32_t right, std::uint64_t now_us);
  // The time between two encoder samples that arrived `arrived_us` apart: whole ENCODERS cycles.
  static std::uint64_t samplingInterval(std::uint64_t arrived_us);
  void onFix(std::int32_t lat_e7, std::int32_t lon_e7);
  void onMagnetic(float heading);  // rad, clockwise from magnetic north

  // True once calibration has seen at least one fix and one magnetic heading.
  bool canStart() const { return cal_fixes_ > 0 && cal_mags_ > 0; }
  // Ends calibration: starts the filters from the averages (call once canStart()).
  void start();
  bool started() const { return started_; }
  // One control period at now_us: predict with the latest IMU values, then apply what arrived.
  // Without IMU samples for kImuStaleUs (an IMU outage) the heading follows the encoders' yaw
  // rate and no acceleration is assumed, instead of integrating a stale rate.
  void cycle(std::uint64_t now_us);
  bool imuStale(std::uint64_t now_us) const;
  static constexpr std::uint64_t kImuStaleUs = 25000;

  Point position() const { return {x_.position(), y_.position()}; }
  float yaw() const { return heading_.yaw(); }                  // rad, ENU
  float speed() const { return speed_; }                        // m/s, encoder forward speed
  float yawRate() const { return gyro_z_ - heading_.bias(); }   // rad/s, bias-corrected
  float encoderYawRate() const { return encoder_yaw_rate_; }    // rad/s, from the wheel counts
  float gyroBias() const { return heading_.bias(); }

 private:
  NavigationConfig nav_;
  DriveConfig drive_;
  LocalFrame frame_;
  AxisKalman x_, y_;
  HeadingFilter heading_;
  bool started_ = false;

  float gyro_z_ = 0.0f, accel_fwd_ = 0.0f, accel_left_ = 0.0f;
  bool have_encoders_ = false;
  std::int32_t last_left_ = 0, last_right_ = 0;
  std::uint64_t last_encoder_us_ = 0;
  float speed_ = 0.0f, encoder_yaw_rate_ = 0.0f;
  std::uint64_t imu_us_ = 0;
  bool have_imu_ = false;
  bool new_speed_ = false, new_fix_ = false, new_mag_ = false;
  Point fix_;
  float mag_yaw_ = 0.0f;

  // Calibration sums (start-up, standing still).
  int cal_fixes_ = 0, cal_mags_ = 0, cal_gyros_ = 0;
  float cal_x_ = 0.0f, cal_y_ = 0.0f, cal_cos_ = 0.0f, cal_sin_ = 0.0f, cal_gyro_ = 0.0f;
};

}  // namespace fw
