#include "firmware/core/firmware.hpp"

#include "firmware/core/elapsed.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace fw {
namespace {

constexpr std::uint64_t kStartWithoutGnssUs = 5000000;  // then dead reckoning from the origin

std::uint16_t saturate16(std::uint64_t v) { return v > 0xFFFF ? 0xFFFF : static_cast<std::uint16_t>(v); }

}  // namespace

Firmware::Firmware(const RobotConfig& config, Hal& hal)
    : c_(config),
      hal_(hal),
      estimator_(config.nav, config.drive),
      locator_(config.camera, config.storage.ball_radius),
      track_(config.storage),
      mission_(c_, map_, track_, ga_scratch_, hal) {}

void Firmware::handle(const Frame& f, std::uint64_t now_us) {
  ++counters_.frames;
  bool ok = true;
  switch (f.id) {
    case msg::BenchControl::kId: {
      msg::BenchControl m;
      if ((ok = msg::parse(f, m))) {
        if (m.command == msg::Command::Reset) reset_requested_ = true;
        else if (m.command != msg::Command::None) pending_command_ = m.command;
      }
      break;
    }
    case msg::Encoders::kId: {
      msg::Encoders m;
      if ((ok = msg::parse(f, m))) estimator_.onEncoders(m.left_count, m.right_count, now_us);
      break;
    }
    case msg::ImuAccel::kId: {
      msg::ImuAccel m;
      if ((ok = msg::parse(f, m))) estimator_.onAccel(m.accel_x, m.accel_y);
      break;
    }
    case msg::ImuGyro::kId: {
      msg::ImuGyro m;
      if ((ok = msg::parse(f, m))) estimator_.onGyro(m.gyro_z, now_us);
      break;
    }
    case msg::ImuHeading::kId: {
      msg::ImuHeading m;
      if ((ok = msg::parse(f, m))) estimator_.onMagnetic(m.heading);
      break;
    }
    case msg::LaserStart::kId: {
      msg::LaserStart m;
      if ((ok = msg::parse(f, m))) track_.onStartRange(m.range, m.status == msg::LaserStart::Status::Valid, now_us);
      break;
    }
    case msg::LaserEnd::kId: {
      msg::LaserEnd m;
      if ((ok = msg::parse(f, m))) track_.onEndRange(m.range, m.status == msg::LaserEnd::Status::Valid, now_us);
      break;
    }
    case msg::GnssStatus::kId: {
      msg::GnssStatus m;
      if ((ok = msg::parse(f, m))) fix_quality_ = m.quality;
      break;
    }
    case msg::GnssFix::kId: {
      msg::GnssFix m;  // latitude and longitude in 1e-7 degree steps
      if ((ok = msg::parse(f, m)) && fix_quality_ != msg::FixQuality::NoFix) estimator_.onFix(m.latitude_raw, m.longitude_raw);
      break;
    }
    case msg::CameraFrame::kId: {
      msg::CameraFrame m;
      if ((ok = msg::parse(f, m))) onCameraFrame(m, now_us);
      break;
    }
    case msg::CameraDetection::kId: {
      msg::CameraDetection m;
      if ((ok = msg::parse(f, m))) onDetection(m, now_us);
      break;
    }
    default:
      ++counters_.unknown_frames;
      return;
  }
  if (!ok) ++counters_.bad_frames;
}

void Firmware::onCameraFrame(const msg::CameraFrame& m, std::uint64_t now_us) {
  if (in_camera_frame_) {  // the previous frame's detections did not all come
    ++counters_.bad_frames;
    endCameraFrame(now_us);
  }
  camera_frame_ = m;
  detections_seen_ = 0;
  // Exposure times are the bench's clock modulo 2^40: in lockstep that is this clock; free-running,
  // this clock is the bench's minus the offset its TIME_MARKs gave.
  const auto exposure = static_cast<std::int64_t>(m.exposure_time_us) - bench_offset_us_;
  camera_pose_ = poseAt(exposure > 0 ? static_cast<std::uint64_t>(exposure) : 0u);
  map_.beginFrame();
  in_camera_frame_ = true;
  if (m.count == 0) endCameraFrame(now_us);
}

void Firmware::onDetection(const msg::CameraDetection& d, std::uint64_t now_us) {
  if (!in_camera_frame_ || d.frame_counter != (camera_frame_.frame_counter & 0xF) || d.index != detections_seen_) {
    ++counters_.bad_frames;
    return;
  }
  ++detections_seen_;
  const Located l = locator_.locate(d.u_left, d.v_left, d.u_right, d.v_right);
  if (l.ok && estimator_.started()) {
    const float c = std::cos(camera_pose_.yaw), s = std::sin(camera_pose_.yaw);
    const Point world{camera_pose_.pos.x + c * l.body.x - s * l.body.y, camera_pose_.pos.y + s * l.body.x + c * l.body.y};
    map_.observe(world, l.range, now_us);
  } else if (!l.ok) {
    ++counters_.rejected_detections;
  }
  if (detections_seen_ >= camera_frame_.count) endCameraFrame(now_us);
}

void Firmware::endCameraFrame(std::uint64_t now_us) {
  in_camera_frame_ = false;
  if (!estimator_.started()) return;
  const PoseAt p = camera_pose_;
  const float c = std::cos(p.yaw), s = std::sin(p.yaw);
  map_.endFrame(now_us, [&](Point w) {
    const float dx = w.x - p.pos.x, dy = w.y - p.pos.y;
    return locator_.expectsToSee({c * dx + s * dy, -s * dx + c * dy});
  });
}

Firmware::PoseAt Firmware::poseAt(std::uint64_t t_us) const {
  if (history_size_ == 0) return {t_us, estimator_.position(), estimator_.yaw()};
  // Newest first: the latest pose not after t (the oldest kept when t is older than all).
  PoseAt best = history_[(history_next_ + kPoseHistory - history_size_) % kPoseHistory];
  for (int k = 1; k <= history_size_; ++k) {
    const PoseAt& h = history_[(history_next_ + kPoseHistory - k) % kPoseHistory];
    if (h.t_us <= t_us) {
      best = h;
      break;
    }
  }
  return best;
}

std::uint32_t Firmware::service(std::uint64_t now_us) {
  if (!clock_started_) {
    clock_started_ = true;
    next_cycle_us_ = now_us;
    boot_us_ = now_us;
  }
  if (now_us >= next_cycle_us_ + 2 * kCycleUs) {  // far behind (a stalled free-running loop): skip
    if (timing_.overruns < 0xFFFF) ++timing_.overruns;
    next_cycle_us_ = now_us;
  }
  while (now_us >= next_cycle_us_) {
    cycle(next_cycle_us_);
    next_cycle_us_ += kCycleUs;
  }
  return static_cast<std::uint32_t>(next_cycle_us_ - now_us);
}

void Firmware::startEstimatorWhenReady(std::uint64_t now_us) {
  if (estimator_.started()) return;
  const std::uint64_t waited = elapsedUs(now_us, boot_us_);
  if ((waited >= c_.mission.boot_us && estimator_.canStart()) || waited >= kStartWithoutGnssUs) estimator_.start();
}

void Firmware::cycle(std::uint64_t now_us) {
  const std::uint32_t start = hal_.cycles();
  startEstimatorWhenReady(now_us);
  const std::uint32_t estimator_start = hal_.cycles();
  estimator_.cycle(now_us);
  estimator_cost_.add(hal_.cycles() - estimator_start);
  history_[history_next_] = {now_us, estimator_.position(), estimator_.yaw()};
  history_next_ = (history_next_ + 1) % kPoseHistory;
  if (history_size_ < kPoseHistory) ++history_size_;

  MissionInputs in;
  in.now_us = now_us;
  in.pose_ready = estimator_.started();
  in.pos = estimator_.position();
  in.yaw = estimator_.yaw();
  in.command = pending_command_;
  pending_command_ = msg::Command::None;
  sendOutputs(mission_.update(in), now_us);

  ++cycles_run_;
  const std::uint32_t counts = hal_.cycles() - start;
  busy_counts_ += counts;
  const std::uint32_t us = counts / hal_.cyclesPerMicrosecond();
  timing_.last_loop_us = saturate16(us);
  if (timing_.last_loop_us > timing_.max_loop_us) timing_.max_loop_us = timing_.last_loop_us;
  if (us > kCycleUs && timing_.overruns < 0xFFFF) ++timing_.overruns;
  timing_.cycle_count = static_cast<std::uint16_t>(cycles_run_);
}

void Firmware::send(const Frame& f) {
  if (!hal_.transmit(f)) ++counters_.tx_failures;
}

void Firmware::sendOutputs(const MissionOutputs& out, std::uint64_t now_us) {
  motion_ = limitRate(out.motion, motion_, static_cast<float>(kCycleUs) * 1e-6f, c_.drive);
  const WheelRpm w = wheelRpm(motion_, c_.drive);
  send(msg::pack(msg::WheelCmd{.left_target_rpm = w.left, .right_target_rpm = w.right, .counter = wheel_counter_++}));
  const std::uint32_t slot = cycles_run_ % 20;
  if (slot % 4 == 1) {
    send(msg::pack(msg::MechCmd{.brush = out.brush,
                                .turntable = out.turntable,
                                .feed = out.feed,
                                .serve_wheel = out.serve_wheel,
                                .counter = mech_counter_++}));
  }
  if (slot % 4 == 2) {
    send(msg::pack(msg::PoseEst{.x = estimator_.position().x,
                                .y = estimator_.position().y,
                                .heading = estimator_.yaw(),
                                .speed = estimator_.speed()}));
    sendMapEntry(now_us);  // in POSE_EST's cycle: the bench reads the entry against that estimate
  }
  if (slot == 3) {
    msg::FwState s;
    s.state = mission_.state();
    s.heartbeat = heartbeat_++;
    s.balls_stored = static_cast<std::uint8_t>(mission_.ballsStored());
    s.trip = static_cast<std::uint8_t>(mission_.trip());
    s.balls_remaining = static_cast<std::uint8_t>(mission_.ballsRemaining());
    s.flags = mission_.flags();
    send(msg::pack(s));
  }
  if (slot == 13) {
    send(msg::pack(timing_));
    const KernelCost& network = mission_.networkCost();
    send(msg::pack(msg::KernelTiming{.estimator_last_cycles = saturate16(estimator_cost_.last),
                                     .estimator_max_cycles = saturate16(estimator_cost_.max),
                                     .network_last_cycles = saturate16(network.last),
                                     .network_max_cycles = saturate16(network.max)}));
  }
}

void Firmware::sendMapEntry(std::uint64_t now_us) {
  msg::MapBall m;  // all zero when the map is empty: Count 0
  const int n = map_.size();
  if (n > 0) {
    if (map_cursor_ >= n) map_cursor_ = 0;  // the map shrank since the last entry sent
    const MappedBall& b = map_[map_cursor_];
    m.x = b.p.x;
    m.y = b.p.y;
    m.index = static_cast<std::uint8_t>(map_cursor_);
    m.count = static_cast<std::uint8_t>(n);
    m.confirmed = b.confirmed;
    m.sightings = static_cast<std::uint8_t>(b.sightings > 0xFF ? 0xFF : b.sightings);
    m.age = static_cast<float>(elapsedUs(now_us, b.last_seen_us)) * 1e-6f;  // s; the packer saturates at 25.5
    map_cursor_ = (map_cursor_ + 1) % n;
  }
  send(msg::pack(m));
}

}  // namespace fw
