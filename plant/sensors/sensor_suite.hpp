#pragma once
// All the robot's sensors together: each model with its schedule and its own random stream
// (named "sensor.<name>", derived from the run seed, so adding or removing a sensor never
// changes another's draws). After each plant step, update() samples what is due and returns
// the samples published by then, in publish-time order.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "common/random.hpp"
#include "plant/plant_def.hpp"
#include "plant/sensors/camera.hpp"
#include "plant/sensors/encoders.hpp"
#include "plant/sensors/gnss.hpp"
#include "plant/sensors/imu.hpp"
#include "plant/sensors/laser.hpp"
#include "plant/truth.hpp"

namespace hil::sensors {

struct SensorSuiteDef {
  StereoCameraDef camera;
  GnssDef gnss;
  EncoderDef encoders;
  ImuDef imu;
  LaserDef start_laser;
  LaserDef end_laser;
  struct Enabled {
    bool camera = true, gnss = true, encoders = true, imu = true, start_laser = true, end_laser = true;
  } enabled;

  // The keys of `sensors` (common/config_archive.hpp): each sensor's section also switches it.
  template <class A>
  void describe(A& a) {
    sensor(a, "camera", enabled.camera, camera, "the stereo camera and its ball detector");
    sensor(a, "gnss", enabled.gnss, gnss, "the BeiDou receiver");
    sensor(a, "imu", enabled.imu, imu, "accelerometer, gyroscope and magnetometer heading");
    sensor(a, "encoders", enabled.encoders, encoders, "the wheel encoders");
    sensor(a, "start_laser", enabled.start_laser, start_laser, "the rangefinder at the track's start");
    sensor(a, "end_laser", enabled.end_laser, end_laser, "the rangefinder at the track's end");
  }

  void validate(const std::string& at = "sensors") const;

 private:
  template <class A, class Def>
  static void sensor(A& a, const char* key, bool& on, Def& def, const char* doc) {
    a.section(key, doc, [&](auto& s) {
      s.field("enabled", on, "", "false: the sensor is not there");
      def.describe(s);
    });
  }
};

using SensorSample = std::variant<CameraFrame, GnssFix, EncoderSample, ImuSample, LaserSample>;

const SampleStamp& stampOf(const SensorSample& s);

class SensorSuite {
 public:
  // Validates `def` (throws ConfigError); the plant definition gives the robot's geometry.
  SensorSuite(const SensorSuiteDef& def, const plant::PlantDef& plant, std::uint64_t seed);

  // Call once per plant step, after the step, with its truth.
  std::span<const SensorSample> update(const plant::Truth& truth);
  // The earliest time at which update() will sample or publish something.
  SimTime nextDue() const;

  const Gnss* gnss() const { return gnss_ ? &gnss_->model : nullptr; }
  const StereoCamera* camera() const { return camera_ ? &camera_->model : nullptr; }

 private:
  template <typename Model>
  struct Channel {
    Model model;
    Schedule schedule;
    Rng rng;
  };
  template <typename Model>
  void poll(std::optional<Channel<Model>>& ch, const plant::Truth& truth);

  std::optional<Channel<StereoCamera>> camera_;
  std::optional<Channel<Gnss>> gnss_;
  std::optional<Channel<Encoders>> encoders_;
  std::optional<Channel<Imu>> imu_;
  std::optional<Channel<Laser>> start_laser_;
  std::optional<Channel<Laser>> end_laser_;
  std::vector<SensorSample> pending_;    // taken, not yet published, in the order taken
  std::vector<SensorSample> published_;  // what the last update() returned
};

}  // namespace hil::sensors
