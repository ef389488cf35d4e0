#pragma once
// What trajectory.png draws, gathered as a tap: the true path and the firmware's estimate
// every 100 ms of simulated time, where balls were captured, where serves started (a MECH_CMD
// that starts the feed rod or serve wheel) and where the robot was when a fault window opened.

#include <vector>

#include <Eigen/Core>

#include "bench/tap.hpp"
#include "fault_injection/fault_schedule.hpp"

namespace hil::bench {

struct Trajectory {
  std::vector<Eigen::Vector2d> truth, estimate;  // m, sampled every 100 ms
  std::vector<Eigen::Vector2d> balls_at_start, captures, serve_starts, fault_starts;
  Eigen::Vector2d final_position{0.0, 0.0};
  double final_heading = 0.0;
};

class TrajectoryTap final : public StopTap {
 public:
  // `windows`: the run's fault windows, as they open.
  TrajectoryTap(const plant::Truth& at_start, const std::vector<faults::AppliedWindow>& windows);
  void observe(const Observation& o) override;
  // The trajectory so far, with `end` as the final pose.
  Trajectory finish(const plant::Truth& end) const;

 private:
  const std::vector<faults::AppliedWindow>& windows_;
  Trajectory tr_;
  SimTime next_sample_;
  bool serving_ = false;
  std::size_t windows_seen_ = 0;
};

}  // namespace hil::bench
