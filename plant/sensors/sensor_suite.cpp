#include "plant/sensors/sensor_suite.hpp"

#include <algorithm>
#include <iterator>

namespace hil::sensors {

void SensorSuiteDef::validate(const std::string& at) const {
  const Validator v(at);
  camera.validate(v.path("camera"));
  gnss.validate(v.path("gnss"));
  encoders.validate(v.path("encoders"));
  imu.validate(v.path("imu"));
  start_laser.validate(v.path("start_laser"));
  end_laser.validate(v.path("end_laser"));
}

const SampleStamp& stampOf(const SensorSample& s) {
  return std::visit([](const auto& x) -> const SampleStamp& { return x.stamp; }, s);
}

SensorSuite::SensorSuite(const SensorSuiteDef& def, const plant::PlantDef& plant, std::uint64_t seed) {
  def.validate();
  auto rng = [&](const char* name) { return Rng::stream(seed, std::string("sensor.") + name); };
  if (def.enabled.camera)
    camera_.emplace(Channel<StereoCamera>{StereoCamera(def.camera, plant.chassis, plant.ball.radius),
                                          Schedule(def.camera.rate), rng("camera")});
  if (def.enabled.gnss) gnss_.emplace(Channel<Gnss>{Gnss(def.gnss), Schedule(def.gnss.rate), rng("gnss")});
  if (def.enabled.encoders)
    encoders_.emplace(Channel<Encoders>{Encoders(def.encoders), Schedule(def.encoders.rate), rng("encoders")});
  if (def.enabled.imu) imu_.emplace(Channel<Imu>{Imu(def.imu), Schedule(def.imu.rate), rng("imu")});
  if (def.enabled.start_laser)
    start_laser_.emplace(Channel<Laser>{Laser(def.start_laser, TrackLaser::Start), Schedule(def.start_laser.rate),
                                        rng("laser.start")});
  if (def.enabled.end_laser)
    end_laser_.emplace(Channel<Laser>{Laser(def.end_laser, TrackLaser::End), Schedule(def.end_laser.rate),
                                      rng("laser.end")});
}

template <typename Model>
void SensorSuite::poll(std::optional<Channel<Model>>& ch, const plant::Truth& truth) {
  if (ch && ch->schedule.take(truth.time)) pending_.emplace_back(ch->model.sample(truth, truth.time, ch->rng));
}

std::span<const SensorSample> SensorSuite::update(const plant::Truth& truth) {
  poll(camera_, truth);
  poll(gnss_, truth);
  poll(encoders_, truth);
  poll(imu_, truth);
  poll(start_laser_, truth);
  poll(end_laser_, truth);

  published_.clear();
  auto due = [&](const SensorSample& s) { return stampOf(s).published <= truth.time; };
  const auto split = std::stable_partition(pending_.begin(), pending_.end(),
                                           [&](const SensorSample& s) { return !due(s); });
  std::move(split, pending_.end(), std::back_inserter(published_));
  pending_.erase(split, pending_.end());
  std::stable_sort(published_.begin(), published_.end(), [](const SensorSample& a, const SensorSample& b) {
    return stampOf(a).published < stampOf(b).published;
  });
  return published_;
}

SimTime SensorSuite::nextDue() const {
  SimTime next = SimTime::max();
  auto consider = [&](const auto& ch) {
    if (ch) next = std::min(next, ch->schedule.next());
  };
  consider(camera_);
  consider(gnss_);
  consider(encoders_);
  consider(imu_);
  consider(start_laser_);
  consider(end_laser_);
  for (const SensorSample& s : pending_) next = std::min(next, stampOf(s).published);
  return next;
}

}  // namespace hil::sensors
