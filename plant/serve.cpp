#include "plant/serve.hpp"

#include <cmath>

#include "common/error.hpp"
#include "plant/storage.hpp"

namespace hil::plant {

void ServeDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(rate > 0.0 && rate <= 100.0, "rate", "must be in (0, 100] balls/s", rate);
  v.check(channel_time >= SimTime::zero(), "channel_time", "must be >= 0", channel_time.toSeconds());
  v.check(launch_speed > 0.0 && launch_speed <= 50.0, "launch_speed", "must be in (0, 50] m/s",
          launch_speed);
  v.check(elevation >= 0.0 && elevation < 1.5707963267948966, "elevation", "must be in [0, π/2) rad",
          elevation);
  v.check(std::isfinite(yaw), "yaw", "must be finite");
  v.check(exit_height > 0.0 && exit_height < 3.0, "exit_height", "must be in (0, 3) m", exit_height);
  v.check(wheel_spinup > 0.0, "wheel_spinup", "must be > 0", wheel_spinup);
  v.check(min_grip_fraction >= 0.0 && min_grip_fraction <= 1.0, "min_grip_fraction",
          "must be in [0, 1]", min_grip_fraction);
  flight.validate(v.path("flight"));
}

ServeMechanism::ServeMechanism(const ServeDef& def)
    : def_(def), feed_period_(SimTime::seconds(1.0 / def.rate)) {}

void ServeMechanism::step(SimTime now, SimTime dt, bool feed_on, bool wheel_on, Storage& storage,
                          std::vector<PlantEvent>& events, std::vector<LaunchRequest>& launches) {
  const double target = wheel_on ? 1.0 : 0.0;
  wheel_ = target + (wheel_ - target) * std::exp(-dt.toSeconds() / def_.wheel_spinup);

  // The rod pushes only into a running wheel: with the wheel stopped the channel is blocked.
  if (feed_on && wheel_on) {
    feed_phase_ += dt;
    while (feed_phase_ >= feed_period_) {
      feed_phase_ -= feed_period_;
      if (storage.ballAtEntrance()) {
        const BallId id = storage.takeFromEntrance();
        channel_.push_back({id, now + def_.channel_time});
        events.push_back({.time = now, .kind = EventKind::BallFed, .ball = id});
      }
    }
  }
  while (!channel_.empty() && channel_.front().at_wheel <= now && wheel_ >= def_.min_grip_fraction) {
    launches.push_back({channel_.front().id, def_.launch_speed * wheel_});
    channel_.pop_front();
  }
}

}  // namespace hil::plant
