#pragma once
// The serve system: a feed-rod motor turns a rod that, once per revolution, pushes the lowest
// ball of the track up the serve channel into a high-speed friction wheel that launches it.
// Balls leave only while both the rod and the wheel run; the wheel spins up with a lag, and a
// ball meeting a slow wheel is launched slower (and lands short).

#include <deque>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/sim_time.hpp"
#include "common/units.hpp"
#include "plant/ball.hpp"
#include "plant/ball_flight.hpp"
#include "plant/events.hpp"

namespace hil::plant {

class Storage;

struct ServeDef {
  double rate = 2.0;                          // balls/s, one per feed-rod revolution
  SimTime channel_time = SimTime::ms(150);    // from the track end up to the friction wheel
  double launch_speed = 2.5;                  // m/s at full friction-wheel speed
  double elevation = degToRad(70.0);          // rad above the floor: a high lob into the bin
  double yaw = kPi;                           // rad, relative to the heading (π: out of the back)
  Eigen::Vector2d exit_offset{-0.10, 0.0};    // m, launch point in the body frame
  double exit_height = 0.30;                  // m, launch point above the floor
  double wheel_spinup = 0.3;                  // s, friction-wheel time constant
  double min_grip_fraction = 0.2;             // below this wheel speed the ball is not launched
  FlightDef flight;

  // The keys of `plant.serve` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("rate", rate, "balls/s", "one per feed-rod revolution");
    a.field("launch_speed", launch_speed, "m/s", "at full friction-wheel speed");
    a.degrees("elevation_deg", elevation, "launch angle above the floor");
    a.field("wheel_spinup", wheel_spinup, "s", "friction-wheel time constant");
  }

  void validate(const std::string& at = "serve") const;
};

// A ball leaving the friction wheel: its speed is already scaled by the wheel's spin.
struct LaunchRequest {
  BallId id;
  double speed;  // m/s
};

class ServeMechanism {
 public:
  explicit ServeMechanism(const ServeDef& def);

  // Runs the rod and the wheel for dt, ending at `now`: feeds from `storage`, appends BallFed
  // events and the balls that reach the wheel to `launches`.
  void step(SimTime now, SimTime dt, bool feed_on, bool wheel_on, Storage& storage,
            std::vector<PlantEvent>& events, std::vector<LaunchRequest>& launches);

  double wheelFraction() const { return wheel_; }
  int inChannel() const { return static_cast<int>(channel_.size()); }

 private:
  struct InChannel {
    BallId id;
    SimTime at_wheel;
  };
  ServeDef def_;
  SimTime feed_period_;
  SimTime feed_phase_ = SimTime::zero();
  double wheel_ = 0.0;
  std::deque<InChannel> channel_;
};

}  // namespace hil::plant
