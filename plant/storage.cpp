#include "plant/storage.hpp"

#include <algorithm>
#include <cassert>

#include "common/error.hpp"

namespace hil::plant {

void StorageDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(track_capacity >= 1 && track_capacity <= 1000, "track_capacity", "must be in [1, 1000]",
          track_capacity);
  v.check(turntable_notches >= 1 && turntable_notches <= 64, "turntable_notches", "must be in [1, 64]",
          turntable_notches);
  v.check(turntable_rpm > 0.0 && turntable_rpm <= 6000.0, "turntable_rpm", "must be in (0, 6000]",
          turntable_rpm);
  v.check(roll_speed > 0.0, "roll_speed", "must be > 0", roll_speed);
  v.check(start_gap >= 0.0, "start_gap", "must be >= 0", start_gap);
}

Storage::Storage(const StorageDef& def, double ball_radius)
    : def_(def),
      radius_(ball_radius),
      length_(def.track_capacity * 2.0 * ball_radius + def.start_gap),
      notch_interval_(SimTime::seconds(60.0 / (def.turntable_rpm * def.turntable_notches))) {}

bool Storage::hasRoom(int in_transit) const {
  return inTurntable() + in_transit < def_.turntable_notches;
}

void Storage::step(SimTime now, SimTime dt, bool turntable_on, std::vector<PlantEvent>& events) {
  if (turntable_on) {
    notch_phase_ += dt;
    while (notch_phase_ >= notch_interval_) {
      notch_phase_ -= notch_interval_;
      const bool entry_clear = track_.empty() || track_.back().s >= 3.0 * radius_ - 1e-9;  // 1e-9: rounding
      if (!turntable_.empty() && inTrack() < def_.track_capacity && entry_clear) {
        track_.push_back({turntable_.front(), radius_});
        events.push_back({.time = now, .kind = EventKind::BallStored, .ball = turntable_.front()});
        turntable_.pop_front();
      }
    }
  }
  const double step_m = def_.roll_speed * dt.toSeconds();
  double stop = length_ - radius_;  // where the front ball rests
  for (TrackBall& b : track_) {
    b.s = std::min(b.s + step_m, stop);
    stop = b.s - 2.0 * radius_;
  }
}

bool Storage::ballAtEntrance() const {
  return !track_.empty() && track_.front().s >= length_ - radius_;
}

BallId Storage::takeFromEntrance() {
  assert(ballAtEntrance());
  const BallId id = track_.front().id;
  track_.pop_front();
  return id;
}

double Storage::startDistance() const {
  return track_.empty() ? length_ : std::max(0.0, track_.back().s - radius_);
}

double Storage::endDistance() const {
  return track_.empty() ? length_ : std::max(0.0, length_ - track_.front().s - radius_);
}

std::vector<double> Storage::positions() const {
  std::vector<double> s;
  s.reserve(track_.size());
  for (const TrackBall& b : track_) s.push_back(b.s);
  return s;
}

}  // namespace hil::plant
