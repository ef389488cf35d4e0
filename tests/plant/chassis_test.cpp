#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "plant_test_support.hpp"

namespace hil::plant {
namespace {

using namespace time_literals;
using testing::drive;
using testing::emptyArena;
using testing::wheelsFor;

// Least-squares circle through points (Kåsa fit): returns {centre x, centre y, radius}.
Eigen::Vector3d fitCircle(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(pts.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(pts.size()));
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const auto& p = pts[static_cast<std::size_t>(i)];
    a.row(i) << p.x(), p.y(), 1.0;
    b(i) = -(p.x() * p.x() + p.y() * p.y());
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  const double cx = -0.5 * s(0), cy = -0.5 * s(1);
  return {cx, cy, std::sqrt(cx * cx + cy * cy - s(2))};
}

TEST(Chassis, DrivesStraightWhenBothWheelsTurnAlike) {
  Plant plant(emptyArena(), 1);
  const auto& c = plant.def().chassis;
  drive(plant, wheelsFor(c, 0.5, 0.0), 4_s);
  const ChassisTruth& t = plant.truth().chassis;
  EXPECT_NEAR(t.pose.position.x(), 0.0, 1e-4);
  EXPECT_NEAR(t.pose.heading, 0.5 * kPi, 1e-5);
  EXPECT_NEAR(t.velocity_body.x(), 0.5, 1e-4);
  // Distance over the ground equals the wheels' rolled distance: no slip at this acceleration.
  const double rolled = 0.5 * c.wheel_radius * (plant.truth().wheels[kLeft].angle + plant.truth().wheels[kRight].angle);
  EXPECT_NEAR(t.pose.position.y(), rolled, 1e-3);
  EXPECT_FALSE(plant.truth().wheels[kLeft].slipping);
}

TEST(Chassis, TurnsInPlaceWithOppositeWheels) {
  Plant plant(emptyArena(), 1);
  const auto& c = plant.def().chassis;
  drive(plant, wheelsFor(c, 0.0, 1.0), 3_s);
  const ChassisTruth& t = plant.truth().chassis;
  EXPECT_LT(t.pose.position.norm(), 1e-3);
  EXPECT_NEAR(t.yaw_rate, 1.0, 1e-4);
  EXPECT_NEAR(t.velocity.norm(), 0.0, 1e-4);
}

TEST(Chassis, HeadingFollowsTheYawRateOverLongRotations) {
  Plant plant(emptyArena(), 1);
  double turned = 0.0, integrated = 0.0, prev = plant.truth().chassis.pose.heading;
  drive(plant, wheelsFor(plant.def().chassis, 0.0, 0.5), 600_s, [&](const Plant& p) {
    const double h = p.truth().chassis.pose.heading;
    turned += wrapAngle(h - prev);
    prev = h;
    integrated += p.truth().chassis.yaw_rate * 1e-3;
    EXPECT_LE(std::abs(h), kPi + 1e-6);
  });
  EXPECT_GT(integrated, 290.0);  // about 48 turns
  EXPECT_NEAR(turned / integrated, 1.0, 1e-4);
}

TEST(Chassis, CommandedArcHasRadiusVOverOmega) {
  for (const auto& [v, w] : {std::pair{0.5, 0.5}, std::pair{0.4, -0.8}, std::pair{0.3, 0.1}}) {
    Plant plant(emptyArena(), 1);
    const auto& c = plant.def().chassis;
    drive(plant, wheelsFor(c, v, w), 1_s);  // past the motors' transient
    std::vector<Eigen::Vector2d> pts;
    drive(plant, wheelsFor(c, v, w), 4_s, [&](const Plant& p) { pts.push_back(p.truth().chassis.pose.position); });
    const double radius = fitCircle(pts)(2);
    EXPECT_NEAR(radius / std::abs(v / w), 1.0, 0.02) << "v=" << v << " w=" << w;
  }
}

TEST(Chassis, WheelsLagTheirTargetsWithinTheMotorLimits) {
  Plant plant(emptyArena(), 1);
  const auto& m = plant.def().chassis.motor;
  double max_accel = 0.0, prev = 0.0;
  drive(plant, {1000.0, 1000.0}, 2_s, [&](const Plant& p) {
    const double w = p.truth().wheels[kLeft].speed;
    max_accel = std::max(max_accel, (w - prev) / 1e-3);
    prev = w;
  });
  EXPECT_NEAR(plant.truth().wheels[kLeft].target, rpmToRadPerSec(m.max_speed_rpm), 1e-9);
  EXPECT_NEAR(plant.truth().wheels[kLeft].speed, rpmToRadPerSec(m.max_speed_rpm), 1e-6);
  EXPECT_LE(max_accel, rpmToRadPerSec(m.max_accel_rpm_per_s) * (1 + 1e-9));
  EXPECT_GT(max_accel, 0.99 * rpmToRadPerSec(m.max_accel_rpm_per_s));
}

TEST(Chassis, WheelsStopWhenCommandsStopArriving) {
  Plant plant(emptyArena(), 1);
  const auto& c = plant.def().chassis;
  drive(plant, wheelsFor(c, 0.5, 0.0), 1_s);
  const SimTime last_cmd = plant.now() - 5_ms;
  SimTime timeout_at = SimTime::max();
  int timeouts = 0;
  while (plant.now() < 2_s) {
    plant.step(plant.now(), 1_ms);
    for (const PlantEvent& e : plant.events())
      if (e.kind == EventKind::WheelCommandTimeout) { ++timeouts; timeout_at = e.time; }
  }
  EXPECT_EQ(timeouts, 1);
  EXPECT_GT(timeout_at - last_cmd, c.command_timeout);
  EXPECT_LE(timeout_at - last_cmd, c.command_timeout + 2_ms);  // noticed at a step start, stamped at its end
  EXPECT_TRUE(plant.truth().wheel_command_timed_out);
  EXPECT_EQ(plant.truth().wheels[kLeft].target, 0.0);
  EXPECT_NEAR(plant.truth().chassis.velocity.norm(), 0.0, 1e-3);
}

TEST(Chassis, KeepsDrivingWhileCommandsArriveInTime) {
  Plant plant(emptyArena(), 1);
  int timeouts = 0;
  drive(plant, wheelsFor(plant.def().chassis, 0.3, 0.0), 3_s,
        [&](const Plant& p) { timeouts += testing::countEvents(p, EventKind::WheelCommandTimeout); });
  EXPECT_EQ(timeouts, 0);
  EXPECT_FALSE(plant.truth().wheel_command_timed_out);
  EXPECT_NEAR(plant.truth().chassis.velocity.norm(), 0.3, 1e-3);
}

TEST(Chassis, WheelsSlipWhenTractionCannotFollowThem) {
  PlantDef def = emptyArena();
  def.chassis.traction_mu = 0.05;  // wet tiles
  Plant plant(def, 1);
  bool slipped = false;
  drive(plant, {200.0, 200.0}, 300_ms, [&](const Plant& p) { slipped |= p.truth().wheels[kLeft].slipping; });
  const WheelTruth& w = plant.truth().wheels[kLeft];
  EXPECT_TRUE(slipped);
  // The encoder side (wheel speed) runs ahead of the ground.
  EXPECT_GT(w.speed * def.chassis.wheel_radius, w.ground_speed + 0.2);
  // Acceleration is what friction allows: mu * g * load share.
  EXPECT_NEAR(plant.truth().chassis.accel_body.x(),
              def.chassis.traction_mu * kStandardGravity * def.chassis.drive_load_fraction, 0.02);
}

TEST(Chassis, IdealRollingNeverSlips) {
  PlantDef def = emptyArena();
  def.chassis.traction_mu = 0.05;
  def.chassis.slip = false;
  Plant plant(def, 1);
  bool slipped = false;
  drive(plant, {200.0, 200.0}, 300_ms, [&](const Plant& p) { slipped |= p.truth().wheels[kLeft].slipping; });
  EXPECT_FALSE(slipped);
  const WheelTruth& w = plant.truth().wheels[kLeft];
  EXPECT_NEAR(w.speed * def.chassis.wheel_radius, w.ground_speed, 1e-4);
}

TEST(Chassis, HittingAWallIsReportedAndTheWheelsSlipAgainstIt) {
  PlantDef def = emptyArena();
  def.start = {{0.0, 4.5}, 0.5 * kPi};  // 0.5 m from the north wall, facing it
  Plant plant(def, 1);
  std::vector<PlantEvent> begins;
  drive(plant, wheelsFor(def.chassis, 0.5, 0.0), 3_s, [&](const Plant& p) {
    for (const PlantEvent& e : p.events())
      if (e.kind == EventKind::CollisionBegin) begins.push_back(e);
  });
  ASSERT_EQ(begins.size(), 1u);
  EXPECT_EQ(begins[0].target.kind, ContactTarget::Kind::Wall);
  EXPECT_EQ(begins[0].target.index, static_cast<std::uint32_t>(WallSide::North));
  EXPECT_NEAR(begins[0].speed, 0.5, 0.05);
  EXPECT_NEAR(begins[0].where.y(), 5.0, 0.01);
  ASSERT_EQ(plant.truth().chassis_contacts.size(), 1u);
  EXPECT_TRUE(plant.truth().wheels[kLeft].slipping);
  EXPECT_NEAR(plant.truth().chassis.pose.position.y(), 5.0 - 0.5 * def.chassis.length, 0.01);

  int ends = 0;
  drive(plant, wheelsFor(def.chassis, -0.3, 0.0), 1_s,
        [&](const Plant& p) { ends += testing::countEvents(p, EventKind::CollisionEnd); });
  EXPECT_EQ(ends, 1);
  EXPECT_TRUE(plant.truth().chassis_contacts.empty());
}

TEST(Chassis, PushingAWallIsOneCollisionEvenWithoutAReleaseTime) {
  PlantDef def = emptyArena();
  def.start = {{0.0, 4.5}, 0.5 * kPi};
  def.contact_release = 0_ms;
  Plant plant(def, 1);
  int begins = 0, ends = 0;
  drive(plant, wheelsFor(def.chassis, 0.5, 0.0), 3_s, [&](const Plant& p) {
    begins += testing::countEvents(p, EventKind::CollisionBegin);
    ends += testing::countEvents(p, EventKind::CollisionEnd);
  });
  EXPECT_LE(begins, 2);  // the bumper may bounce once
  EXPECT_EQ(begins - ends, 1);
}

TEST(Chassis, HittingAnObstacleNamesIt) {
  PlantDef def = emptyArena();
  def.arena.obstacles.push_back({.shape = ObstacleDef::Shape::Circle, .position = {-2.0, 0.0}, .radius = 0.03});
  def.arena.obstacles.push_back({.shape = ObstacleDef::Shape::Box, .position = {0.0, 1.0},
                                 .half_extents = {0.2, 0.03}});
  Plant plant(def, 1);
  std::vector<PlantEvent> begins;
  drive(plant, wheelsFor(def.chassis, 0.4, 0.0), 3_s, [&](const Plant& p) {
    for (const PlantEvent& e : p.events())
      if (e.kind == EventKind::CollisionBegin) begins.push_back(e);
  });
  ASSERT_EQ(begins.size(), 1u);
  EXPECT_EQ(begins[0].target.kind, ContactTarget::Kind::Obstacle);
  EXPECT_EQ(begins[0].target.index, 1u);
  EXPECT_NEAR(plant.truth().chassis.pose.position.y(), 1.0 - 0.03 - 0.5 * def.chassis.length, 0.01);
}

}  // namespace
}  // namespace hil::plant
