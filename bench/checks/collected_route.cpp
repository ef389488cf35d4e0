#include "bench/checks/collected_route.hpp"

#include <algorithm>

#include "bench/checks/check.hpp"

namespace hil::bench {

void CollectedRoute::observe(const Observation& o) {
  if (!started_) {
    started_ = true;
    for (const plant::FloorBall& b : o.truth.floor) start_balls_.push_back(b.position);
    last_pos_ = o.truth.chassis.pose.position;
  }
  // The interval since the previous stop counts with the state the firmware had set then.
  const Eigen::Vector2d p = o.truth.chassis.pose.position;
  if (!serving_ && !done_) {
    driven_ += (p - last_pos_).norm();
    moving_time_ += o.t - last_t_;
  }
  last_pos_ = p;
  last_t_ = o.t;
  for (const DecodedFrame& d : o.from_firmware)
    if (d.group == fwif::Group::MechCmd) serving_ = servingCommand(d);
  for (const plant::PlantEvent& e : o.events) {
    if (e.kind == plant::EventKind::BallCaptured) {
      trip_.push_back(e.where);
      if (std::find(collected_ids_.begin(), collected_ids_.end(), e.ball) == collected_ids_.end()) collected_ids_.push_back(e.ball);
    }
    if (e.kind == plant::EventKind::BallCleared) last_cleared_ = e.time;
  }
  if (serving_ && !trip_.empty()) closeTrip();
  cleared_ = o.truth.cleared;
  if (cleared_ == balls() && balls() > 0) done_ = true;
}

void CollectedRoute::finish() {
  if (!trip_.empty()) closeTrip();
}

void CollectedRoute::closeTrip() {
  Eigen::Vector2d at{0.0, 0.0};  // the clearing point
  for (const Eigen::Vector2d& b : trip_) {
    route_ += (b - at).norm();
    at = b;
  }
  route_ += at.norm();
  trips_.push_back(std::move(trip_));
  trip_.clear();
}

}  // namespace hil::bench
