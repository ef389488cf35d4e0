#pragma once
// The storage system: a turntable that buffers balls from the collector exit in its notches and
// drops one into the track whenever a notch passes the drop point, and a sloped "人"-shaped
// track in which balls roll to the low end (the serve entrance) or stop behind the ball ahead.
// Two laser rangefinders look along the track: the one at the start measures to the nearest
// ball (small ⇒ full), the one at the end to the ball waiting at the entrance (small ⇒ not
// empty). No physics engine here: the storage is inside the robot.

#include <deque>
#include <string>
#include <vector>

#include "common/sim_time.hpp"
#include "plant/ball.hpp"
#include "plant/events.hpp"

namespace hil::plant {

struct StorageDef {
  int track_capacity = 8;      // balls; the paper's experiment collects 8 per trip (10 in its planning)
  int turntable_notches = 4;   // notches, also the most balls the turntable buffers
  double turntable_rpm = 30.0; // turntable speed: a notch passes every 60 / (rpm · notches) s
  double roll_speed = 0.3;     // m/s, balls rolling down the track
  double start_gap = 0.010;    // m, free track between the start laser and the last ball of a full track

  // The keys of `plant.storage` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("track_capacity", track_capacity, "balls", "the track's capacity");
    a.field("turntable_notches", turntable_notches, "", "notches, also the most balls the turntable buffers");
    a.field("turntable_rpm", turntable_rpm, "rpm", "turntable speed");
    a.field("roll_speed", roll_speed, "m/s", "balls rolling down the track");
    a.field("start_gap", start_gap, "m", "free track between the start laser and a full track's last ball");
  }

  void validate(const std::string& at = "storage") const;
};

class Storage {
 public:
  Storage(const StorageDef& def, double ball_radius);

  // Whether the turntable can take one more ball, counting those still on their way to it.
  bool hasRoom(int in_transit) const;
  void receive(BallId id) { turntable_.push_back(id); }
  // Turns the turntable (when on) and lets the track balls roll for dt, ending at `now`.
  void step(SimTime now, SimTime dt, bool turntable_on, std::vector<PlantEvent>& events);

  // A ball rests at the serve entrance, where the feed rod can push it.
  bool ballAtEntrance() const;
  BallId takeFromEntrance();

  int inTurntable() const { return static_cast<int>(turntable_.size()); }
  int inTrack() const { return static_cast<int>(track_.size()); }
  double trackLength() const { return length_; }
  // True laser ranges (m) to the nearest ball surface; the track length when it is empty.
  double startDistance() const;
  double endDistance() const;
  // Ball centres along the track, from the start (0) to the end (trackLength()), front first.
  std::vector<double> positions() const;

 private:
  struct TrackBall {
    BallId id;
    double s;  // m, centre along the track from the start
  };
  StorageDef def_;
  double radius_;
  double length_;
  SimTime notch_interval_;
  SimTime notch_phase_ = SimTime::zero();
  std::deque<BallId> turntable_;
  std::deque<TrackBall> track_;  // front (nearest the serve entrance) first
};

}  // namespace hil::plant
