#include "bench/checks/check_defs.hpp"

#include "common/error.hpp"

namespace hil::bench {

void ChecksDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(commands.max_rpm > 0.0, "commands.max_rpm", "must be > 0", commands.max_rpm);
  v.check(commands.max_yaw_accel > 0.0, "commands.max_yaw_accel", "must be > 0", commands.max_yaw_accel);
  v.check(cycles.tolerance >= SimTime::zero(), "cycles.tolerance", "must be >= 0");
  v.check(cycles.heartbeat_gap > SimTime::zero(), "cycles.heartbeat_gap", "must be > 0");
  v.check(latency.max > SimTime::zero(), "latency.max", "must be > 0");
  v.check(serve.clearing_radius > 0.0, "serve.clearing_radius", "must be > 0", serve.clearing_radius);
  v.check(serve.max_duration > SimTime::zero(), "serve.max_duration", "must be > 0");
  v.check(serve.empty_running >= SimTime::zero(), "serve.empty_running", "must be >= 0");
  v.check(serve.resume_within > SimTime::zero(), "serve.resume_within", "must be > 0");
  v.check(mission.collected >= -1 && mission.cleared >= -1, "mission.collected", "must be >= 0, or -1 for all");
  v.check(mission.v0 > 0.0, "mission.v0", "must be > 0", mission.v0);
  v.check(mission.min_speed_rate >= 0.0, "mission.min_speed_rate", "must be >= 0", mission.min_speed_rate);
  v.check(estimator.mean > 0.0 && estimator.max >= estimator.mean, "estimator.max", "needs 0 < mean <= max");
  v.check(safety.max_collisions >= 0, "safety.max_collisions", "must be >= 0", safety.max_collisions);
  v.check(safety.still_speed >= 0.0, "safety.still_speed", "must be >= 0", safety.still_speed);
  v.check(safety.settle >= SimTime::zero(), "safety.settle", "must be >= 0");
  v.check(loop_time.max_us > 0 && loop_time.max_overruns >= 0, "loop_time.max_us", "needs max_us > 0, max_overruns >= 0");
  v.check(protocol.max_bad_frames >= 0, "protocol.max_bad_frames", "must be >= 0", protocol.max_bad_frames);
}

}  // namespace hil::bench
