#pragma once
// The mission, as the paper's workflow (fig. 2) with the scan and plan steps it implies:
// Boot (estimator calibrating) → Scan (turn in place, mapping balls) → Plan (the GA, a few
// generations per cycle) → Collect (the trip's balls in order) → Return (to the clearing point,
// when the trip is done or the start laser says full) → Serve (serve wheel, then feed rod,
// until the end laser says empty; the next trip's GA runs meanwhile) → Plan the next trip (what
// the serve left of it) while balls are known, else explore scan
// points on a ring → Standby when none remain. A Stop command parks the robot (Idle) until
// Start. Served balls land serve_offset behind the robot, so Return drives through the clearing
// point and stops serve_offset beyond it: the landing point is the clearing point.

#include <cstdint>

#include "firmware/core/ball_map.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/guidance.hpp"
#include "firmware/core/messages.hpp"
#include "firmware/core/planners.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/track_monitor.hpp"

namespace fw {

struct MissionInputs {
  std::uint64_t now_us = 0;
  bool pose_ready = false;     // the estimator has started
  Point pos;                   // m, estimated
  float yaw = 0.0f;            // rad, estimated ENU heading
  msg::Command command = msg::Command::None;
};

struct MissionOutputs {
  Motion motion;
  bool brush = false, turntable = false, feed = false, serve_wheel = false;
};

// FW_STATE.Flags bits.
enum MissionFlag : std::uint8_t {
  kFlagTrackFull = 1 << 0,
  kFlagTargetVisible = 1 << 1,
  kFlagServeTimedOut = 1 << 2,
  kFlagTargetSkipped = 1 << 3,  // a ball was given up on (not reached in time)
  kFlagExploring = 1 << 4,
  kFlagServeByCount = 1 << 5,   // the end laser went silent or stuck: the serve ran by the stored count
};

class Mission {
 public:
  // `clock` times the NN-PID's evaluations (networkCost()).
  Mission(const RobotConfig& config, BallMap& map, TrackMonitor& track, GaScratch& scratch, CycleCounter& clock);

  MissionOutputs update(const MissionInputs& in);

  msg::State state() const { return state_; }
  int trip() const { return trip_; }
  int ballsStored() const;  // balls aboard: the map's count until the start laser's has settled
  // µs after the last ball driven over before the start laser's settled count may overrule the
  // map's: the ramp (0.3 s) and a turntable notch (0.5 s) put a real ball on the track by then,
  // where it keeps the start range moving until it has rolled to rest. With the laser's 0.4 s
  // stillness debounce a miscount lasts under 2 s (the bench's state check allows 2.5 s).
  static constexpr std::uint64_t kCountSettleUs = 1500000;
  int ballsRemaining() const { return map_.confirmedCount(); }
  std::uint8_t flags() const { return flags_; }
  // The current trip's planned length (m), origin → balls → origin; 0 before the first plan.
  float plannedTripLength() const { return trip_length_; }
  std::uint32_t targetId() const { return trip_pos_ < trip_n_ ? trip_ids_[trip_pos_] : 0; }
  const KernelCost& networkCost() const { return guidance_.networkCost(); }

 private:
  void enter(msg::State s, std::uint64_t now_us);
  MissionOutputs scan(const MissionInputs& in);
  MissionOutputs plan(const MissionInputs& in);
  MissionOutputs collect(const MissionInputs& in);
  MissionOutputs goHome(const MissionInputs& in);
  MissionOutputs serve(const MissionInputs& in);
  MissionOutputs explore(const MissionInputs& in);
  void afterScan(std::uint64_t now_us);
  void startPlan(int capacity);
  bool nextTarget(std::uint64_t now_us);
  int capacityLeft() const;
  void settleCount(std::uint64_t now_us);

  RobotConfig c_;
  BallMap& map_;
  TrackMonitor& track_;
  GaRun ga_;
  Rng rng_;
  Guidance guidance_;

  msg::State state_ = msg::State::Boot;
  msg::State resume_ = msg::State::Scan;  // where Start resumes after Stop
  std::uint64_t entered_us_ = 0;
  std::uint8_t flags_ = 0;
  int trip_ = 0;
  int collected_in_trip_ = 0;
  std::uint64_t last_taken_us_ = 0;  // the last ball driven over, by the map

  // Scan: turn in place one full turn.
  float scan_turned_ = 0.0f, scan_last_yaw_ = 0.0f;
  // Plan: the balls being planned, by map id.
  std::uint32_t plan_ids_[kMaxBalls] = {};
  Point plan_points_[kMaxBalls];
  int plan_n_ = 0;
  // Collect: the trip's balls, by map id.
  std::uint32_t trip_ids_[kMaxBalls] = {};
  int trip_n_ = 0, trip_pos_ = 0;
  float trip_length_ = 0.0f;
  std::uint64_t target_since_us_ = 0;
  float target_budget_s_ = 0.0f;
  // Return: through the clearing point, then serve_offset on.
  bool passing_ = false;
  int serving_balls_ = 0;  // stored when the serve began
  // Explore: the next scan point on the ring.
  int explore_next_ = 0;
  bool exploring_ = false;
  bool planned_ahead_ = false;  // the next trip's GA started with the serve (runs while it serves)
};

}  // namespace fw
