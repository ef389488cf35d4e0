#include "bench/taps/trajectory_tap.hpp"

#include "bench/checks/check.hpp"

namespace hil::bench {

TrajectoryTap::TrajectoryTap(const plant::Truth& at_start, const std::vector<faults::AppliedWindow>& windows)
    : windows_(windows) {
  for (const plant::FloorBall& b : at_start.floor) tr_.balls_at_start.push_back(b.position);
}

void TrajectoryTap::observe(const Observation& o) {
  for (const plant::PlantEvent& e : o.events)
    if (e.kind == plant::EventKind::BallCaptured) tr_.captures.push_back(e.where);
  for (const DecodedFrame& d : o.from_firmware) {
    if (d.group != fwif::Group::MechCmd) continue;
    const bool now = servingCommand(d);
    if (now && !serving_) tr_.serve_starts.push_back(o.truth.chassis.pose.position);
    serving_ = now;
  }
  if (o.t >= next_sample_) {
    next_sample_ = o.t + SimTime::ms(100);
    tr_.truth.push_back(o.truth.chassis.pose.position);
    if (o.firmware.pose) tr_.estimate.push_back({o.firmware.pose->x, o.firmware.pose->y});
  }
  for (; windows_seen_ < windows_.size(); ++windows_seen_) tr_.fault_starts.push_back(o.truth.chassis.pose.position);
}

Trajectory TrajectoryTap::finish(const plant::Truth& end) const {
  Trajectory t = tr_;
  t.final_position = end.chassis.pose.position;
  t.final_heading = end.chassis.pose.heading;
  return t;
}

}  // namespace hil::bench
