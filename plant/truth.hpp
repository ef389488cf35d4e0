#pragma once
// Ground truth: a plain struct the plant fills after each step. Sensors sample it, checks
// compare against it; nothing in it points back into the physics engine.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "common/pose.hpp"
#include "common/sim_time.hpp"
#include "plant/ball.hpp"
#include "plant/events.hpp"
#include "plant/side.hpp"

namespace hil::plant {

struct ChassisTruth {
  Pose2 pose;
  Eigen::Vector2d velocity{0.0, 0.0};       // m/s, world frame
  Eigen::Vector2d velocity_body{0.0, 0.0};  // m/s, body frame (x forward, y left)
  double yaw_rate = 0.0;                    // rad/s, counter-clockwise
  Eigen::Vector2d accel{0.0, 0.0};          // m/s², world frame, mean over the last step
  Eigen::Vector2d accel_body{0.0, 0.0};     // m/s², body frame
  double yaw_accel = 0.0;                   // rad/s²
};

struct WheelTruth {
  double angle = 0.0;         // rad, cumulative wheel rotation (what an encoder counts)
  double speed = 0.0;         // rad/s
  double target = 0.0;        // rad/s, the driver's target after its clamp
  double ground_speed = 0.0;  // m/s, contact point over the ground along the heading
  bool slipping = false;      // traction limit reached in the last step
};

struct FloorBall {
  BallId id = kNoBall;
  Eigen::Vector2d position{0.0, 0.0};  // m
  Eigen::Vector2d velocity{0.0, 0.0};  // m/s
};

struct FlyingBall {
  BallId id = kNoBall;
  SimTime launched;
  SimTime lands;
  Eigen::Vector2d from{0.0, 0.0};  // m, launch point
  Eigen::Vector2d to{0.0, 0.0};    // m, landing point
};

struct StorageTruth {
  int in_collector = 0;        // on the ramp between brush and turntable
  int in_turntable = 0;        // waiting in turntable notches
  int in_track = 0;            // in the storage track
  int in_channel = 0;          // in the serve channel, waiting for the friction wheel
  int track_capacity = 0;
  double track_length = 0.0;   // m
  double start_distance = 0.0; // m, true range of the track-start laser to the nearest ball (small ⇒ full)
  double end_distance = 0.0;   // m, true range of the track-end laser (small ⇒ a ball waits to be served)
  bool collector_blocked = false;  // storage cannot take another ball: the brush pushes instead

  int aboard() const { return in_collector + in_turntable + in_track + in_channel; }  // every ball the robot holds
};

struct MechanismTruth {
  bool brush = false;
  bool turntable = false;
  bool feed = false;
  bool serve_wheel = false;
  double serve_wheel_fraction = 0.0;  // friction-wheel speed / nominal
};

struct Truth {
  SimTime time;
  std::uint64_t step = 0;  // steps taken
  ChassisTruth chassis;
  std::array<WheelTruth, 2> wheels;  // kLeft, kRight
  bool wheel_command_timed_out = false;
  std::vector<FloorBall> floor;   // by id
  std::vector<FlyingBall> flying; // by launch time
  StorageTruth storage;
  MechanismTruth mechanisms;
  int captured = 0;  // balls taken by the brush since the start
  int cleared = 0;   // balls landed in the clearing bin since the start
  std::vector<ContactTarget> chassis_contacts;  // walls/obstacles touching the chassis now
};

// 64-bit digest of every field, for determinism tests and reports.
std::uint64_t hashTruth(const Truth& truth);

}  // namespace hil::plant
