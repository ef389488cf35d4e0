#include "firmware/core/mission.hpp"

#include "firmware/core/elapsed.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace fw {
namespace {

constexpr std::uint64_t kVisibleUs = 150000;  // a sighting this recent steers directly

MissionOutputs stopped() { return {}; }

MissionOutputs collecting(Motion m) {
  MissionOutputs o;
  o.motion = m;
  o.brush = o.turntable = true;
  return o;
}

}  // namespace

Mission::Mission(const RobotConfig& config, BallMap& map, TrackMonitor& track, GaScratch& scratch, CycleCounter& clock)
    : c_(config),
      map_(map),
      track_(track),
      ga_(scratch),
      rng_(config.mission.plan_seed),
      guidance_(config.mission, config.pid, trainedNnPidWeights(), clock) {}

int Mission::ballsStored() const {
  const int in_track = track_.ballsInTrack();
  return collected_in_trip_ > in_track ? collected_in_trip_ : in_track;
}

// The map's count leads the laser's by the ramp, the turntable and the roll down the track. Once
// no ball has been driven over for longer than one takes to come in and the start range holds
// still, the laser is the truth: a ball mapped twice, or pushed aside instead of taken, must not
// stay counted (it ended trips early and misreported BallsStored for up to 45 s). A full track
// is the exception: balls may wait in the turntable, out of the laser's sight.
void Mission::settleCount(std::uint64_t now_us) {
  const int in_track = track_.ballsInTrack();
  if (collected_in_trip_ > in_track && track_.startSettled() && !track_.full(now_us) &&
      elapsedUs(now_us, last_taken_us_) > kCountSettleUs)
    collected_in_trip_ = in_track;
}

int Mission::capacityLeft() const {
  const int left = c_.storage.trip_capacity - ballsStored();
  return left > 1 ? left : 1;
}

void Mission::enter(msg::State s, std::uint64_t now_us) {
  state_ = s;
  entered_us_ = now_us;
  guidance_.retarget();
  if (s == msg::State::Scan) scan_turned_ = 0.0f;
  if (s == msg::State::Return) passing_ = false;
  if (s == msg::State::Idle) planned_ahead_ = false;  // a stopped serve's plan is stale by the start
  if (s == msg::State::Serve) serving_balls_ = ballsStored() > 0 ? ballsStored() : c_.storage.track_capacity;
}

MissionOutputs Mission::update(const MissionInputs& in) {
  if (in.command == msg::Command::Stop && state_ != msg::State::Idle && state_ != msg::State::Boot) {
    enter(msg::State::Idle, in.now_us);
  } else if (in.command == msg::Command::Start && state_ == msg::State::Idle) {
    enter(resume_, in.now_us);
  }
  flags_ = static_cast<std::uint8_t>(flags_ & ~(kFlagTrackFull | kFlagTargetVisible));
  if (track_.full(in.now_us)) flags_ |= kFlagTrackFull;
  settleCount(in.now_us);
  switch (state_) {
    case msg::State::Boot:
      if (in.pose_ready) enter(msg::State::Scan, in.now_us);
      scan_last_yaw_ = in.yaw;
      return stopped();
    case msg::State::Scan: return scan(in);
    case msg::State::Plan: return plan(in);
    case msg::State::Collect: return collect(in);
    case msg::State::Return: return goHome(in);
    case msg::State::Serve: return serve(in);
    case msg::State::Idle:
    case msg::State::Standby:
    case msg::State::Fault: return stopped();
  }
  return stopped();
}

MissionOutputs Mission::scan(const MissionInputs& in) {
  scan_turned_ += std::fabs(wrapPi(in.yaw - scan_last_yaw_));
  scan_last_yaw_ = in.yaw;
  if (scan_turned_ >= 2.0f * kPi) {
    afterScan(in.now_us);
    return stopped();
  }
  return collecting({0.0f, c_.mission.scan_rate});
}

void Mission::afterScan(std::uint64_t now_us) {
  if (map_.confirmedCount() > 0) {
    startPlan(capacityLeft());
    enter(msg::State::Plan, now_us);
  } else if (explore_next_ < c_.mission.explore_points) {
    exploring_ = true;
    flags_ |= kFlagExploring;
    enter(msg::State::Collect, now_us);  // driving to a scan point, brush on
    trip_n_ = trip_pos_ = 0;
  } else {
    enter(msg::State::Standby, now_us);
  }
}

void Mission::startPlan(int capacity) {
  plan_n_ = map_.confirmed(plan_points_, plan_ids_, kMaxBalls);
  ga_.begin(plan_points_, plan_n_, capacity, c_.mission.ga, rng_);
}

MissionOutputs Mission::plan(const MissionInputs& in) {
  if (!ga_.advance(c_.mission.plan_generations_per_cycle)) return stopped();
  const Route r = ga_.best();
  trip_n_ = r.trip_start[1] - r.trip_start[0];
  for (int k = 0; k < trip_n_; ++k) trip_ids_[k] = plan_ids_[r.order[r.trip_start[0] + k]];
  trip_length_ = tripLength(plan_points_, r.order + r.trip_start[0], trip_n_);
  trip_pos_ = 0;
  target_since_us_ = 0;  // a new trip: its first target starts its own clock
  exploring_ = false;
  flags_ = static_cast<std::uint8_t>(flags_ & ~kFlagExploring);
  enter(msg::State::Collect, in.now_us);
  nextTarget(in.now_us);
  return stopped();
}

bool Mission::nextTarget(std::uint64_t now_us) {
  const std::uint32_t before = targetId();
  while (trip_pos_ < trip_n_ && map_.find(trip_ids_[trip_pos_]) == nullptr) ++trip_pos_;
  if (trip_pos_ >= trip_n_) return false;
  if (targetId() != before || target_since_us_ == 0) {
    guidance_.retarget();
    target_since_us_ = now_us;
    target_budget_s_ = 0.0f;
  }
  return true;
}

MissionOutputs Mission::collect(const MissionInputs& in) {
  const float c = std::cos(in.yaw), s = std::sin(in.yaw);
  const MissionConfig& m = c_.mission;
  const int taken = map_.collect([&](Point p) {
    const float dx = p.x - in.pos.x, dy = p.y - in.pos.y;
    const float fwd = c * dx + s * dy, left = -s * dx + c * dy;
    return fwd >= m.capture_x_min && fwd <= m.capture_x_max && std::fabs(left) <= m.capture_half_width;
  });
  if (taken > 0) {
    collected_in_trip_ += taken;
    last_taken_us_ = in.now_us;
  }
  if (exploring_) return explore(in);
  const bool trip_over = !nextTarget(in.now_us);
  if (trip_over && ballsStored() == 0) {  // nothing collected (all skipped or gone): no serve
    afterScan(in.now_us);
    return collecting({});
  }
  if (track_.full(in.now_us) || ballsStored() >= c_.storage.trip_capacity || trip_over) {
    enter(msg::State::Return, in.now_us);
    return collecting({});
  }
  const MappedBall& ball = *map_.find(targetId());
  const bool visible = elapsedUs(in.now_us, ball.last_seen_us) < kVisibleUs;
  if (visible) flags_ |= kFlagTargetVisible;
  const Point target = visible ? ball.last : ball.p;
  if (target_budget_s_ == 0.0f) target_budget_s_ = 3.0f * distance(in.pos, target) / m.cruise_speed + 8.0f;
  if (static_cast<float>(elapsedUs(in.now_us, target_since_us_)) * 1e-6f > target_budget_s_) {
    flags_ |= kFlagTargetSkipped;  // not reached in time: leave it for a later trip
    map_.markSkipped(targetId());
    ++trip_pos_;
    target_since_us_ = 0;
    return collecting({});
  }
  return collecting(guidance_.toward(target, in.pos, in.yaw, m.cruise_speed));
}

MissionOutputs Mission::explore(const MissionInputs& in) {
  const MissionConfig& m = c_.mission;
  if (map_.confirmedCount() > 0) {  // seen on the way
    startPlan(capacityLeft());
    enter(msg::State::Plan, in.now_us);
    return stopped();
  }
  const float a = 2.0f * kPi * static_cast<float>(explore_next_) / static_cast<float>(m.explore_points);
  const Point target{m.explore_radius * std::cos(a), m.explore_radius * std::sin(a)};
  const bool timed_out = elapsedUs(in.now_us, entered_us_) > static_cast<std::uint64_t>(3.0f * 2.0f * m.explore_radius / m.cruise_speed * 1e6f);
  if (distance(in.pos, target) < 0.3f || timed_out) {
    ++explore_next_;
    exploring_ = false;
    flags_ = static_cast<std::uint8_t>(flags_ & ~kFlagExploring);
    enter(msg::State::Scan, in.now_us);
    return collecting({});
  }
  return collecting(guidance_.toward(target, in.pos, in.yaw, m.cruise_speed));
}

MissionOutputs Mission::goHome(const MissionInputs& in) {
  const MissionConfig& m = c_.mission;
  const float d = std::hypot(in.pos.x, in.pos.y);
  const bool timed_out = elapsedUs(in.now_us, entered_us_) > 60000000ULL;
  if (!passing_ && d < 2.0f * m.arrive_tolerance) passing_ = true;
  if ((passing_ && d >= m.serve_offset) || timed_out) {  // a return that takes a minute serves where it is
    enter(msg::State::Serve, in.now_us);
    // The next trip is planned while this one is served (seconds, standing), for the storage
    // emptied: the robot need not stand again to plan once the track is empty.
    planned_ahead_ = map_.confirmedCount() > 0;
    if (planned_ahead_) startPlan(c_.storage.trip_capacity);
    return stopped();
  }
  if (passing_) return collecting({m.approach_speed, 0.0f});
  return collecting(guidance_.toward(Point{}, in.pos, in.yaw, m.cruise_speed));
}

MissionOutputs Mission::serve(const MissionInputs& in) {
  const MissionConfig& m = c_.mission;
  const std::uint64_t t = elapsedUs(in.now_us, entered_us_);
  if (planned_ahead_) ga_.advance(m.plan_generations_per_cycle);
  MissionOutputs o;
  o.serve_wheel = o.turntable = true;
  o.feed = t >= m.spinup_us;
  bool emptied = o.feed && t >= m.spinup_us + 500000 && track_.empty(in.now_us);
  // A silent or stuck end laser cannot say "empty": serve for as long as the stored balls take,
  // with margin.
  if (track_.endSilent(in.now_us, 1000000) || track_.endStuck(in.now_us, 1500000)) {
    flags_ |= kFlagServeByCount;
    const std::uint64_t by_count = m.spinup_us + 1000000 + 700000ULL * static_cast<std::uint64_t>(serving_balls_);
    emptied = emptied || t >= by_count;
  }
  const bool timed_out = t >= m.serve_timeout_us;
  if (!emptied && !timed_out) return o;
  if (timed_out) flags_ |= kFlagServeTimedOut;
  else track_.emptied();  // the end laser (or the stored count) says so
  collected_in_trip_ = 0;
  ++trip_;
  if (planned_ahead_) {
    planned_ahead_ = false;
    // A serve that timed out or went by count may have left balls in the track: the plan made
    // for an empty one would overfill it.
    if (capacityLeft() != c_.storage.trip_capacity) startPlan(capacityLeft());
    enter(msg::State::Plan, in.now_us);  // its last generations, if the serve was quicker than them
  } else if (map_.confirmedCount() > 0) {
    startPlan(capacityLeft());
    enter(msg::State::Plan, in.now_us);
  } else {
    enter(msg::State::Scan, in.now_us);  // look again before exploring or standing by
  }
  return stopped();
}

}  // namespace fw
