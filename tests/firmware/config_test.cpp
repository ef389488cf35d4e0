// The firmware's calibration defaults (firmware/core/config.hpp) describe the robot the bench
// models by default: each value against the plant's or the sensors' own default.
#include "firmware/core/config.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "plant/plant_def.hpp"
#include "plant/sensors/sensor_suite.hpp"
#include "plant/storage.hpp"

namespace {

using hil::plant::PlantDef;
using hil::sensors::SensorSuiteDef;

constexpr double kTol = 1e-6;  // a float default against its double counterpart

TEST(FirmwareConfig, DriveDefaultsMatchTheChassisMotorsAndEncoders) {
  const fw::DriveConfig d = fw::RobotConfig{}.drive;
  const PlantDef plant;
  EXPECT_NEAR(d.wheel_radius, plant.chassis.wheel_radius, kTol);
  EXPECT_NEAR(d.track_width, plant.chassis.track_width, kTol);
  EXPECT_EQ(d.counts_per_rev, SensorSuiteDef{}.encoders.counts_per_rev);
  EXPECT_GT(d.max_wheel_rpm, 0.0f);
  EXPECT_LT(d.max_wheel_rpm, plant.chassis.motor.max_speed_rpm);
}

TEST(FirmwareConfig, CameraDefaultsMatchTheStereoCamera) {
  const fw::CameraConfig c = fw::RobotConfig{}.camera;
  const hil::sensors::StereoCameraDef cam = SensorSuiteDef{}.camera;
  const hil::sensors::CameraIntrinsics& k = cam.intrinsics;
  EXPECT_NEAR(c.fx, k.fx, kTol);
  EXPECT_NEAR(c.fy, k.fy, kTol);
  EXPECT_NEAR(c.cx, k.cx, kTol);
  EXPECT_NEAR(c.cy, k.cy, kTol);
  EXPECT_EQ(c.width, k.width);
  EXPECT_EQ(c.height, k.height);
  const std::vector<double> fw_dist{c.k1, c.k2, c.p1, c.p2, c.k3};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(fw_dist[i], k.distortion[i], kTol) << "distortion " << i;
  EXPECT_NEAR(c.baseline, cam.baseline, kTol);
  EXPECT_NEAR(c.mount_x, cam.mount.x(), kTol);
  EXPECT_NEAR(c.mount_y, cam.mount.y(), kTol);
  EXPECT_NEAR(c.height_above_floor, cam.height, kTol);
  EXPECT_NEAR(c.pitch, cam.pitch, kTol);
  // The firmware ignores detections beyond a range the camera still reports, and assumes no
  // less pixel noise than the detector has.
  EXPECT_LE(c.max_range, cam.max_range);
  EXPECT_GE(c.pixel_sigma, cam.pixel_noise);
}

TEST(FirmwareConfig, NavigationDefaultsMatchTheGnssOriginAndDeclination) {
  const fw::NavigationConfig n = fw::RobotConfig{}.nav;
  const SensorSuiteDef s;
  EXPECT_EQ(n.origin_lat_e7, std::llround(s.gnss.origin.lat_deg * 1e7));
  EXPECT_EQ(n.origin_lon_e7, std::llround(s.gnss.origin.lon_deg * 1e7));
  EXPECT_NEAR(n.declination, s.imu.declination, kTol);
}

TEST(FirmwareConfig, StorageDefaultsMatchTheTrackAndBall) {
  const fw::StorageConfig c = fw::RobotConfig{}.storage;
  const PlantDef plant;
  EXPECT_EQ(c.track_capacity, plant.storage.track_capacity);
  EXPECT_NEAR(c.ball_radius, plant.ball.radius, kTol);
  EXPECT_NEAR(c.start_gap, plant.storage.start_gap, kTol);
}

// The start laser's range with `balls` balls in the plant's track, once they have rolled to rest.
double startRangeWith(int balls) {
  const PlantDef plant;
  hil::plant::Storage storage(plant.storage, plant.ball.radius);
  std::vector<hil::plant::PlantEvent> events;
  const hil::SimTime dt = hil::SimTime::ms(10);
  hil::SimTime now = hil::SimTime::zero();
  hil::plant::BallId next = 0;
  for (int i = 0; i < 6000 && storage.inTrack() < balls; ++i) {  // up to a minute
    if (static_cast<int>(next) < balls && storage.hasRoom(0)) storage.receive(next++);
    now += dt;
    storage.step(now, dt, true, events);
  }
  for (int i = 0; i < 500; ++i) {  // five seconds to roll down
    now += dt;
    storage.step(now, dt, false, events);
  }
  EXPECT_EQ(storage.inTrack(), balls);
  return storage.startDistance();
}

TEST(FirmwareConfig, FullRangeLiesBetweenAFullTrackAndOneBallFewer) {
  const fw::StorageConfig c = fw::RobotConfig{}.storage;
  const double diameter = 2.0 * c.ball_radius;
  // The plant's own track agrees with the geometry the threshold is chosen from...
  const double full = startRangeWith(c.track_capacity), one_fewer = startRangeWith(c.track_capacity - 1);
  EXPECT_NEAR(full, c.start_gap, 1e-6);
  EXPECT_NEAR(one_fewer, c.start_gap + diameter, 1e-6);
  // ... and the threshold separates the two.
  EXPECT_GT(c.full_range, full);
  EXPECT_LT(c.full_range, one_fewer);
}

}  // namespace
