#include "firmware/core/ball_map.hpp"

namespace fw {

void BallMap::beginFrame() {
  for (int i = 0; i < count_; ++i) balls_[i].seen_this_frame = false;
}

void BallMap::observe(Point world, float range, std::uint64_t now_us) {
  const float gate = def_.gate + def_.gate_per_m * range;
  int best = -1;
  float best_d = gate;
  for (int i = 0; i < count_; ++i) {
    const float d = distance(balls_[i].p, world);
    if (d < best_d && !balls_[i].seen_this_frame) {
      best = i;
      best_d = d;
    }
  }
  if (best < 0) {
    if (count_ == kMaxBalls) return;  // full: the ball is seen again once one is collected
    MappedBall& b = balls_[count_++];
    b = MappedBall{};
    b.p = b.last = world;
    b.id = next_id_++;
    b.sightings = 1;
    b.last_seen_us = now_us;
    b.seen_this_frame = true;
    b.confirmed = def_.confirm_sightings <= 1;
    return;
  }
  MappedBall& b = balls_[best];
  if (b.sightings < 0xFFFF) ++b.sightings;
  const int n = b.sightings < def_.average_window ? b.sightings : def_.average_window;
  const float w = 1.0f / static_cast<float>(n);
  b.p.x += w * (world.x - b.p.x);
  b.p.y += w * (world.y - b.p.y);
  b.last = world;
  b.misses = 0;
  b.last_seen_us = now_us;
  b.seen_this_frame = true;
  if (b.sightings >= def_.confirm_sightings) b.confirmed = true;
}

namespace {
bool plannable(const MappedBall& b) { return b.confirmed && b.skips < kMaxSkips; }
}  // namespace

int BallMap::confirmedCount() const {
  int n = 0;
  for (int i = 0; i < count_; ++i) n += plannable(balls_[i]) ? 1 : 0;
  return n;
}

void BallMap::markSkipped(std::uint32_t id) {
  for (int i = 0; i < count_; ++i)
    if (balls_[i].id == id && balls_[i].skips < 255) ++balls_[i].skips;
}

int BallMap::confirmed(Point* out, std::uint32_t* ids, int max) const {
  int n = 0;
  for (int i = 0; i < count_ && n < max; ++i) {
    if (!plannable(balls_[i])) continue;
    out[n] = balls_[i].p;
    ids[n] = balls_[i].id;
    ++n;
  }
  return n;
}

const MappedBall* BallMap::find(std::uint32_t id) const {
  for (int i = 0; i < count_; ++i)
    if (balls_[i].id == id) return &balls_[i];
  return nullptr;
}

}  // namespace fw
