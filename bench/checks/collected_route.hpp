#pragma once
// The mission as the truth saw it, for the checks that judge it (mission, route): the balls on
// the floor at the start, the capture points in the order the brush really took them, cut into
// trips at the serves (the paper's s_p: each trip from and back to the clearing point), the
// distance driven and the time spent outside serves until the last ball is cleared.

#include <vector>

#include <Eigen/Core>

#include "bench/tap.hpp"

namespace hil::bench {

class CollectedRoute {
 public:
  void observe(const Observation& o);
  void finish();  // closes the trip under way

  const std::vector<Eigen::Vector2d>& startBalls() const { return start_balls_; }  // m
  int balls() const { return static_cast<int>(start_balls_.size()); }
  int collected() const { return static_cast<int>(collected_ids_.size()); }  // a ball fetched twice counts once
  int cleared() const { return cleared_; }
  bool done() const { return done_; }                 // every ball cleared
  double routeMetres() const { return route_; }       // s_p
  // The capture points (m) of each closed trip, in capture order.
  const std::vector<std::vector<Eigen::Vector2d>>& trips() const { return trips_; }
  double drivenMetres() const { return driven_; }     // outside serves, until done
  SimTime movingTime() const { return moving_time_; } // outside serves, until done
  SimTime lastCleared() const { return last_cleared_; }

 private:
  void closeTrip();

  bool started_ = false, serving_ = false, done_ = false;
  int cleared_ = 0;
  std::vector<Eigen::Vector2d> start_balls_, trip_;
  std::vector<std::vector<Eigen::Vector2d>> trips_;
  std::vector<plant::BallId> collected_ids_;
  double route_ = 0.0, driven_ = 0.0;
  Eigen::Vector2d last_pos_{0.0, 0.0};
  SimTime last_t_, moving_time_, last_cleared_;
};

}  // namespace hil::bench
