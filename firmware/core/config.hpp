#pragma once
// What the firmware knows about its robot: calibration and tuning, as a flash-resident struct.
// The defaults describe the robot hilbench's plant models by default; a test keeps the two in
// step (tests/firmware/config_test.cpp). Units in the comments; angles in radians.

#include <cstdint>

#include "firmware/core/axis_kalman.hpp"
#include "firmware/core/nn_pid.hpp"
#include "firmware/core/planners.hpp"

namespace fw {

struct DriveConfig {
  float wheel_radius = 0.05f;      // m
  float track_width = 0.30f;       // m between the wheels' contact lines
  std::int32_t counts_per_rev = 1320;  // encoder counts per wheel revolution (quadrature)
  float max_wheel_rpm = 190.0f;    // commands are clamped here (the motors top out at 200)
  float max_accel = 1.5f;          // m/s², forward acceleration of the commanded motion
  float max_yaw_accel = 5.0f;      // rad/s², angular acceleration of the commanded motion
};

struct CameraConfig {
  float fx = 457.0f, fy = 457.0f, cx = 320.0f, cy = 240.0f;  // px
  float k1 = -0.10f, k2 = 0.01f, p1 = 0.0f, p2 = 0.0f, k3 = 0.0f;  // OpenCV distortion model
  int width = 640, height = 480;   // px
  float baseline = 0.06f;          // m between the optical centres
  float mount_x = 0.18f, mount_y = 0.0f;  // m, midpoint of the cameras in the body frame
  float height_above_floor = 0.25f;       // m
  float pitch = 0.436332f;         // rad (25°) down from the horizontal
  float pixel_sigma = 0.7f;        // px, detector noise assumed by the depth fusion and gate
  float max_range = 4.5f;          // m, detections further away are ignored
};

struct NavigationConfig {
  std::int32_t origin_lat_e7 = 419000000;   // the clearing point, 1e-7 degree (41.9° N)
  std::int32_t origin_lon_e7 = 1234000000;  // 123.4° E
  float declination = -0.167552f;  // rad, east positive (Shenyang ≈ 9.6° W)
  float mag_sigma = 0.03f;         // rad, magnetic heading noise + residual bias
  float gyro_bias_walk = 1e-5f;    // rad/s per √s, random walk of the gyro bias
  float gyro_sigma = 0.0015f;      // rad/s, per sample
  AxisKalmanDef axis;              // the paper's per-axis filter
};

struct StorageConfig {
  int track_capacity = 8;          // balls the track holds
  int trip_capacity = 8;           // balls per trip (the paper's experiment)
  float ball_radius = 0.02f;       // m
  float start_gap = 0.01f;         // m, start laser to the last ball of a full track
  float full_range = 0.04f;        // m: a start-laser range below this means the track is full
  float empty_range = 0.06f;       // m: an end-laser range above this means no ball waits
  std::uint32_t full_debounce_us = 400000;   // a ball rolling past the start laser reads short ~0.2 s
  std::uint32_t empty_debounce_us = 1500000; // the turntable and the roll down can pause the stream
};

struct MissionConfig {
  float cruise_speed = 0.5f;       // m/s, the paper's v0
  float approach_speed = 0.3f;     // m/s within approach_distance of a ball
  float approach_distance = 0.6f;  // m
  float scan_rate = 0.8f;          // rad/s, turning in place to look around
  float capture_x_min = 0.08f;     // m, body-frame box in which a ball counts as collected:
  float capture_x_max = 0.26f;     //    from under the front to the brush's reach,
  float capture_half_width = 0.13f;//    across the brush
  float serve_offset = 0.58f;      // m, served balls land this far behind the robot's centre
  float arrive_tolerance = 0.08f;  // m
  std::uint32_t spinup_us = 600000;      // serve wheel spin-up before the feed rod turns
  std::uint32_t boot_us = 1000000;       // averaging GNSS and heading while standing still
  std::uint32_t serve_timeout_us = 20000000;  // a serve that never empties the track ends here
  float explore_radius = 3.5f;     // m, scan points on a ring when no ball is known
  int explore_points = 4;
  GaParams ga;                     // the paper's GA (Table 5)
  // GA generations per 5 ms control cycle. One generation for 16 balls costs ~107 000 cycles on
  // the F407 (hil_stm32f4_self_test, docs/qemu.md): two keep a plan cycle near 1.4 ms, inside
  // loop_time's 2 ms budget, and 500 generations take 250 cycles (1.25 s, standing; the paper's
  // GA took 1.06 s on a PC).
  int plan_generations_per_cycle = 2;
  std::uint32_t plan_seed = 1;
};

struct RobotConfig {
  DriveConfig drive;
  CameraConfig camera;
  NavigationConfig nav;
  StorageConfig storage;
  MissionConfig mission;
  NnPidDef pid;
};

}  // namespace fw
