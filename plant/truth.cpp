#include "plant/truth.hpp"

#include "common/hash.hpp"

namespace hil::plant {

static void vec(Fnv1a& h, const Eigen::Vector2d& v) {
  h.f64(v.x());
  h.f64(v.y());
}

std::uint64_t hashTruth(const Truth& t) {
  Fnv1a h;
  h.i64(t.time.count());
  h.u64(t.step);
  const ChassisTruth& c = t.chassis;
  vec(h, c.pose.position);
  h.f64(c.pose.heading);
  vec(h, c.velocity);
  vec(h, c.velocity_body);
  h.f64(c.yaw_rate);
  vec(h, c.accel);
  vec(h, c.accel_body);
  h.f64(c.yaw_accel);
  for (const WheelTruth& w : t.wheels) {
    h.f64(w.angle);
    h.f64(w.speed);
    h.f64(w.target);
    h.f64(w.ground_speed);
    h.u64(w.slipping);
  }
  h.u64(t.wheel_command_timed_out);
  h.u64(t.floor.size());
  for (const FloorBall& b : t.floor) {
    h.u64(b.id);
    vec(h, b.position);
    vec(h, b.velocity);
  }
  h.u64(t.flying.size());
  for (const FlyingBall& f : t.flying) {
    h.u64(f.id);
    h.i64(f.launched.count());
    h.i64(f.lands.count());
    vec(h, f.from);
    vec(h, f.to);
  }
  const StorageTruth& s = t.storage;
  for (int n : {s.in_collector, s.in_turntable, s.in_track, s.in_channel, s.track_capacity})
    h.i64(n);
  h.f64(s.track_length);
  h.f64(s.start_distance);
  h.f64(s.end_distance);
  h.u64(s.collector_blocked);
  const MechanismTruth& m = t.mechanisms;
  for (bool on : {m.brush, m.turntable, m.feed, m.serve_wheel}) h.u64(on);
  h.f64(m.serve_wheel_fraction);
  h.i64(t.captured);
  h.i64(t.cleared);
  h.u64(t.chassis_contacts.size());
  for (const ContactTarget& ct : t.chassis_contacts) {
    h.u64(static_cast<std::uint64_t>(ct.kind));
    h.u64(ct.index);
  }
  return h.digest();
}

}  // namespace hil::plant
