#pragma once
// The balls the robot believes are on the floor, in world coordinates. Each camera frame's
// located detections are matched to the map (nearest within a gate that widens with range);
// matched balls are averaged in, unmatched detections start tentative entries. A ball becomes
// confirmed after `confirm_sightings` sightings; a tentative one not seen again soon is dropped
// (ghosts do not repeat); a confirmed one that stays unseen for `miss_limit` frames in which the
// camera should have seen it is dropped too (it was taken away, or was never there). Balls that
// enter the collector's capture box are removed and counted as collected. Fixed capacity.

#include <cstdint>

#include "firmware/core/elapsed.hpp"

#include "firmware/core/geometry.hpp"
#include "firmware/core/route.hpp"

namespace fw {

struct BallMapDef {
  float gate = 0.15f;            // m, match distance at zero range...
  float gate_per_m = 0.06f;      // ...growing by this per metre of range
  int confirm_sightings = 3;
  int average_window = 12;       // sightings averaged; later ones follow a slow drift
  int miss_limit = 20;           // expected-but-unseen frames before a confirmed ball is dropped
  std::uint32_t tentative_life_us = 1500000;
};

struct MappedBall {
  Point p;                      // m, averaged position
  Point last;                   // m, from the latest sighting alone
  std::uint32_t id = 0;         // stable for the ball's life in the map
  std::uint16_t sightings = 0;
  std::uint16_t misses = 0;
  std::uint64_t last_seen_us = 0;
  bool seen_this_frame = false;
  bool confirmed = false;       // seen often enough to plan for
  std::uint8_t skips = 0;       // trips that gave up on reaching it
};

inline constexpr int kMaxSkips = 2;  // a ball given up on this often is no longer planned for

class BallMap {
 public:
  using Def = BallMapDef;
  explicit BallMap(const BallMapDef& def = {}) : def_(def) {}

  void beginFrame();
  // A located ball at `world`, `range` metres from the robot.
  void observe(Point world, float range, std::uint64_t now_us);
  // Ends the frame: `expected(i)` says whether ball i should have been seen.
  template <typename Expected>
  void endFrame(std::uint64_t now_us, Expected expected) {
    for (int i = 0; i < count_;) {
      MappedBall& b = balls_[i];
      if (!b.seen_this_frame) {
        if (!b.confirmed ? elapsedUs(now_us, b.last_seen_us) > def_.tentative_life_us
                      : (expected(b.p) && ++b.misses > def_.miss_limit)) {
          remove(i);
          continue;
        }
      }
      ++i;
    }
  }
  // Removes the balls for which `inside(p)` holds (the capture box); returns how many.
  template <typename Inside>
  int collect(Inside inside) {
    int n = 0;
    for (int i = 0; i < count_;) {
      if (balls_[i].confirmed && inside(balls_[i].p)) {
        remove(i);
        ++n;
      } else {
        ++i;
      }
    }
    collected_ += n;
    return n;
  }
  void clear() { count_ = 0; }

  int size() const { return count_; }
  const MappedBall& operator[](int i) const { return balls_[i]; }
  // Confirmed balls not given up on (fewer than kMaxSkips skips).
  int confirmedCount() const;
  // Their positions and ids, in map order; returns how many.
  int confirmed(Point* out, std::uint32_t* ids, int max) const;
  const MappedBall* find(std::uint32_t id) const;
  void markSkipped(std::uint32_t id);
  int collected() const { return collected_; }

 private:
  void remove(int i) { balls_[i] = balls_[--count_]; }

  BallMapDef def_;
  MappedBall balls_[kMaxBalls];
  int count_ = 0;
  std::uint32_t next_id_ = 1;
  int collected_ = 0;
};

}  // namespace fw
