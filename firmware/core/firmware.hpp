#pragma once
// The reference firmware: inputs as frames, a 5 ms control cycle (estimator → ball map →
// mission → wheel and mechanism commands), outputs as frames at the catalogue's cycle times
// (WHEEL_CMD every cycle; MECH_CMD and POSE_EST every 20 ms; FW_STATE, LOOP_TIMING and
// KERNEL_TIMING every 100 ms, staggered so no cycle sends them all; MAP_BALL, one ball-map entry
// in turn, with each POSE_EST). Time is passed in: the target's loop (lockstep or free-running, run_loops.hpp)
// says when each frame arrived and what time it is.
// All memory is inside the object (about 30 KB, mostly the GA's scratch); a target allocates
// one statically. A BENCH_CONTROL Reset asks the target to construct it afresh.

#include <cstdint>

#include "firmware/core/ball_map.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/hal.hpp"
#include "firmware/core/messages.hpp"
#include "firmware/core/mission.hpp"
#include "firmware/core/planners.hpp"
#include "firmware/core/pose_estimator.hpp"
#include "firmware/core/stereo_locator.hpp"
#include "firmware/core/track_monitor.hpp"

namespace fw {

inline constexpr std::uint32_t kCycleUs = 5000;

struct FirmwareCounters {
  std::uint32_t frames = 0;          // frames handled
  std::uint32_t unknown_frames = 0;  // ids the firmware does not read
  std::uint32_t bad_frames = 0;      // known ids with a wrong length or out-of-sequence detections
  std::uint32_t tx_failures = 0;
  std::uint32_t rejected_detections = 0;  // not a ball on the floor (ghosts, mismatched pairs)
};

class Firmware {
 public:
  Firmware(const RobotConfig& config, Hal& hal);

  // One received frame, arrived at now_us.
  void handle(const Frame& f, std::uint64_t now_us);
  // Runs the control cycles due by now_us; returns µs until the next one is due.
  std::uint32_t service(std::uint64_t now_us);
  bool resetRequested() const { return reset_requested_; }
  // The bench's clock minus this one's, in µs (a free-running target learns it from the bench's
  // TIME_MARKs; 0 in lockstep, where SYNC's time is this clock): the bench's timestamps in its
  // frames (CAMERA_FRAME's exposure) are converted with it.
  void setBenchClockOffset(std::int64_t offset_us) { bench_offset_us_ = offset_us; }

  const PoseEstimator& estimator() const { return estimator_; }
  const BallMap& map() const { return map_; }
  const Mission& mission() const { return mission_; }
  const FirmwareCounters& counters() const { return counters_; }
  std::uint32_t cyclesRun() const { return cycles_run_; }
  // Cycle-counter counts spent in control cycles since start (for benchmarks and reports).
  std::uint64_t busyCounts() const { return busy_counts_; }

 private:
  struct PoseAt {
    std::uint64_t t_us = 0;
    Point pos;
    float yaw = 0.0f;
  };
  static constexpr int kPoseHistory = 64;  // 320 ms of cycles: covers the camera's latency

  void cycle(std::uint64_t now_us);
  void startEstimatorWhenReady(std::uint64_t now_us);
  void onCameraFrame(const msg::CameraFrame& m, std::uint64_t now_us);
  void onDetection(const msg::CameraDetection& d, std::uint64_t now_us);
  void endCameraFrame(std::uint64_t now_us);
  PoseAt poseAt(std::uint64_t t_us) const;
  void send(const Frame& f);
  void sendOutputs(const MissionOutputs& out, std::uint64_t now_us);
  void sendMapEntry(std::uint64_t now_us);

  RobotConfig c_;
  Hal& hal_;
  PoseEstimator estimator_;
  StereoLocator locator_;
  BallMap map_;
  TrackMonitor track_;
  GaScratch ga_scratch_;
  Mission mission_;

  std::uint64_t next_cycle_us_ = 0;
  bool clock_started_ = false;
  std::uint64_t boot_us_ = 0;
  std::uint32_t cycles_run_ = 0;
  std::uint64_t busy_counts_ = 0;
  msg::Command pending_command_ = msg::Command::None;
  bool reset_requested_ = false;
  msg::FixQuality fix_quality_ = msg::FixQuality::Dgps;  // until a GNSS_STATUS says otherwise

  PoseAt history_[kPoseHistory];
  int history_next_ = 0, history_size_ = 0;

  bool in_camera_frame_ = false;
  msg::CameraFrame camera_frame_;
  int detections_seen_ = 0;
  PoseAt camera_pose_;

  Motion motion_;  // the last commanded motion, rate-limited
  std::uint8_t wheel_counter_ = 0, mech_counter_ = 0, heartbeat_ = 0;
  int map_cursor_ = 0;  // the map entry the next MAP_BALL reports
  msg::LoopTiming timing_;
  KernelCost estimator_cost_;  // estimator_.cycle(): the position axes' Kalman filters and the heading's
  FirmwareCounters counters_;
  std::int64_t bench_offset_us_ = 0;  // bench clock − this clock
};

}  // namespace fw
