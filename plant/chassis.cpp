#include "plant/chassis.hpp"

#include <cmath>

#include <box2d/b2_body.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>
#include <box2d/b2_world.h>

#include "common/error.hpp"
#include "common/units.hpp"
#include "plant/fixture_tag.hpp"
#include "plant/length_scale.hpp"

namespace hil::plant {

void ChassisDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(length > 0.05 && length < 5.0, "length", "must be in (0.05, 5) m", length);
  v.check(width > 0.05 && width < 5.0, "width", "must be in (0.05, 5) m", width);
  v.check(std::abs(footprint_offset) < 0.5 * length, "footprint_offset",
          "must keep the axle under the footprint", footprint_offset);
  v.check(mass >= 0.1 && mass <= 1000.0, "mass", "must be in [0.1, 1000] kg", mass);  // Box2D's floats, a robot's range
  v.check(wheel_radius > 0.005 && wheel_radius < 1.0, "wheel_radius", "must be in (0.005, 1) m",
          wheel_radius);
  v.check(track_width > 0.02 && track_width <= 2.0 * width, "track_width",
          "must be > 0.02 m and no wider than twice the footprint", track_width);
  v.check(drive_load_fraction > 0.0 && drive_load_fraction <= 1.0, "drive_load_fraction",
          "must be in (0, 1]", drive_load_fraction);
  v.check(traction_mu > 0.0, "traction_mu", "must be > 0", traction_mu);
  v.check(restitution >= 0.0 && restitution <= 1.0, "restitution", "must be in [0, 1]", restitution);
  v.check(friction >= 0.0, "friction", "must be >= 0", friction);
  v.check(command_timeout > SimTime::zero(), "command_timeout", "must be > 0",
          command_timeout.toSeconds());
  motor.validate(v.path("motor"));
}

Chassis::Chassis(b2World& world, const ChassisDef& def, const Pose2& start,
                 float restitution_threshold)
    : def_(def), body_(nullptr), motors_{WheelMotor(def.motor), WheelMotor(def.motor)} {
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = toB2(start.position);
  bd.angle = static_cast<float>(start.heading);
  bd.allowSleep = false;
  bd.bullet = true;  // fast against 40 mm balls
  body_ = world.CreateBody(&bd);

  b2PolygonShape box;
  box.SetAsBox(toB2(0.5 * def.length), toB2(0.5 * def.width),
               b2Vec2(toB2(def.footprint_offset), 0.0f), 0.0f);
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = 0.0f;  // mass set below, centred on the axle
  fd.restitution = static_cast<float>(def.restitution);
  fd.friction = static_cast<float>(def.friction);
  fd.restitutionThreshold = restitution_threshold;
  fd.userData.pointer = FixtureTag{FixtureKind::ChassisBody, 0}.pack();
  body_->CreateFixture(&fd);

  inertia_ = def.mass * (def.length * def.length + def.width * def.width) / 12.0 +
             def.mass * def.footprint_offset * def.footprint_offset;
  b2MassData md;
  md.mass = static_cast<float>(def.mass);
  md.center = b2Vec2(0.0f, 0.0f);
  md.I = inertiaToB2(inertia_);
  body_->SetMassData(&md);
}

void Chassis::stepMotors(double left_target, double right_target, SimTime dt) {
  motors_[kLeft].step(left_target, dt);
  motors_[kRight].step(right_target, dt);
}

void Chassis::applyTraction(SimTime dt) {
  const Pose2 p = pose();
  const Eigen::Vector2d v = velocity();
  const double omega = yawRate();
  const double r = def_.wheel_radius, half_track = 0.5 * def_.track_width;
  const double wl = motors_[kLeft].speed(), wr = motors_[kRight].speed();

  // Body-frame velocity now and the one the wheels roll at.
  const double vx = v.dot(p.forward()), vy = v.dot(p.left());
  const double vx_target = 0.5 * r * (wl + wr);
  const double omega_target = r * (wr - wl) / def_.track_width;

  // Impulse (body frame) that reaches it, split onto the wheels: longitudinal shares from the
  // force and torque balance, the lateral share evenly (both contact points lie on the axle).
  const double px = def_.mass * (vx_target - vx);
  const double py = def_.mass * (0.0 - vy);
  const double lz = inertia_ * (omega_target - omega);
  std::array<Eigen::Vector2d, 2> wheel{
      Eigen::Vector2d{0.5 * px - lz / (2.0 * half_track), 0.5 * py},
      Eigen::Vector2d{0.5 * px + lz / (2.0 * half_track), 0.5 * py}};

  const double limit =
      def_.traction_mu * 0.5 * def_.drive_load_fraction * def_.mass * kStandardGravity * dt.toSeconds();
  for (int s = 0; s < 2; ++s) {
    const double n = wheel[s].norm();
    slipping_[s] = def_.slip && n > limit;
    if (slipping_[s]) wheel[s] *= limit / n;
  }

  const double px_applied = wheel[kLeft].x() + wheel[kRight].x();
  const double py_applied = wheel[kLeft].y() + wheel[kRight].y();
  const double lz_applied = half_track * (wheel[kRight].x() - wheel[kLeft].x());
  const Eigen::Vector2d v_new =
      v + (px_applied * p.forward() + py_applied * p.left()) / def_.mass;
  body_->SetLinearVelocity(toB2(v_new));
  body_->SetAngularVelocity(static_cast<float>(omega + lz_applied / inertia_));
}

void Chassis::wrapHeading() {
  const float a = body_->GetAngle();
  if (std::abs(a) > static_cast<float>(kPi))
    body_->SetTransform(body_->GetPosition(), static_cast<float>(std::remainder(static_cast<double>(a), 2.0 * kPi)));
}

Pose2 Chassis::pose() const {
  return {fromB2(body_->GetPosition()), static_cast<double>(body_->GetAngle())};
}

Eigen::Vector2d Chassis::velocity() const { return fromB2(body_->GetLinearVelocity()); }

double Chassis::yawRate() const { return static_cast<double>(body_->GetAngularVelocity()); }

double Chassis::groundSpeed(Side side) const {
  const double along = velocity().dot(pose().forward());
  const double turn = yawRate() * 0.5 * def_.track_width;
  return side == kLeft ? along - turn : along + turn;
}

}  // namespace hil::plant
