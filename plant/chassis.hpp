#pragma once
// The differential-drive chassis: a rigid footprint on two driven wheels (plus a passive castor)
// whose wheel speeds come from two motors. Each step the wheels' rolling and lateral-friction
// constraints are solved as one impulse on the body, limited per wheel by its friction circle;
// when the demanded impulse exceeds it the wheel slips (the encoders then disagree with the
// ground motion). Body frame: x forward, y left, origin at the middle of the axle.

#include <array>
#include <string>

#include <Eigen/Core>

#include "common/pose.hpp"
#include "common/sim_time.hpp"
#include "plant/motor.hpp"
#include "plant/side.hpp"

class b2Body;
class b2World;

namespace hil::plant {

struct ChassisDef {
  double length = 0.40;              // m, footprint along x
  double width = 0.34;               // m, footprint along y
  double footprint_offset = 0.0;     // m, footprint centre ahead of the axle
  double mass = 6.0;                 // kg, aluminium frame, battery and mechanisms
  double wheel_radius = 0.05;        // m, 100 mm drive wheels
  double track_width = 0.30;         // m, between the wheels' contact lines
  double drive_load_fraction = 0.8;  // share of the weight on the driven wheels (the castor takes the rest)
  double traction_mu = 0.8;          // rubber tyre on concrete or sealed wood
  bool slip = true;                  // false: ideal rolling, the friction limit is ignored
  double restitution = 0.1;          // bumper against walls
  double friction = 0.3;             // body against balls and walls
  SimTime command_timeout = SimTime::ms(100);  // motor driver stops the wheels without commands
  WheelMotorDef motor;

  // The keys of `plant.chassis` (common/config_archive.hpp); the motor is `plant.motor`.
  template <class A>
  void describe(A& a) {
    a.field("length", length, "m", "footprint along x (forward)");
    a.field("width", width, "m", "footprint along y");
    a.field("mass", mass, "kg", "frame, battery and mechanisms");
    a.field("wheel_radius", wheel_radius, "m", "drive wheels");
    a.field("track_width", track_width, "m", "between the wheels' contact lines");
    a.field("traction_mu", traction_mu, "", "tyre friction coefficient");
    a.field("slip", slip, "", "false: ideal rolling, the friction limit is ignored");
    a.field("command_timeout", command_timeout, "", "the motor driver stops the wheels without commands");
  }

  void validate(const std::string& at = "chassis") const;
};

class Chassis {
 public:
  Chassis(b2World& world, const ChassisDef& def, const Pose2& start, float restitution_threshold);

  // Motors follow the targets (rad/s at the wheel) for dt.
  void stepMotors(double left_target, double right_target, SimTime dt);
  // Drives the body from the wheels: velocity change that satisfies rolling without slip and no
  // lateral motion, limited per wheel to mu * N * dt.
  void applyTraction(SimTime dt);
  // Keeps Box2D's single-precision body angle within [-π, π]: left to grow, each step's turn is
  // rounded ever more coarsely and the heading drifts from the integrated yaw rate.
  void wrapHeading();

  Pose2 pose() const;
  Eigen::Vector2d velocity() const;  // m/s, world frame
  double yawRate() const;            // rad/s, counter-clockwise
  // Speed of a wheel's contact point over the ground along the heading (m/s).
  double groundSpeed(Side side) const;
  const WheelMotor& motor(Side side) const { return motors_[side]; }
  bool slipping(Side side) const { return slipping_[side]; }
  const ChassisDef& def() const { return def_; }
  b2Body* body() const { return body_; }

 private:
  ChassisDef def_;
  b2Body* body_;
  std::array<WheelMotor, 2> motors_;
  std::array<bool, 2> slipping_{false, false};
  double inertia_;  // kg·m² about the axle centre
};

}  // namespace hil::plant
