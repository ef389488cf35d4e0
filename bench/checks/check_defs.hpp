#pragma once
// The budgets of the bench's checks, as a scenario sets them (`checks:` in the YAML). Each
// check can be switched off with `enabled: false`. Units in the comments.

#include <string>

#include "common/sim_time.hpp"

namespace hil::bench {

struct CommandCheckDef {
  bool enabled = true;
  double max_rpm = 200.0;       // |wheel target| allowed (the motors' top speed)
  double max_yaw_accel = 6.0;   // rad/s², angular acceleration implied by successive commands
};

struct CycleCheckDef {
  bool enabled = true;
  SimTime tolerance = SimTime::ms(1);       // allowed deviation of each interval from the DBC cycle time
  SimTime heartbeat_gap = SimTime::ms(250); // longest silence of FW_STATE, or a skipped heartbeat count
};

struct LatencyCheckDef {
  bool enabled = true;
  SimTime max = SimTime::ms(10);  // sensor frame → the firmware's next wheel command
};

struct ServeCheckDef {
  bool enabled = true;
  double clearing_radius = 1.0;          // m: serving starts only this close to the clearing point
  bool require_full = false;             // true: only with a full track (else a trip may end short)
  SimTime max_duration = SimTime::s(20); // one serve, start to stop
  SimTime empty_running = SimTime::s(3); // feed rod running on an empty storage, at most
  SimTime resume_within = SimTime::s(15);// collecting again after a serve while balls remain
};

struct MissionCheckDef {
  bool enabled = true;
  int collected = -1;         // balls that must be collected; -1: all
  int cleared = -1;           // balls that must land in the bin; -1: all
  bool t_limit = true;        // require t < T_limit = 2 s_p / v0 (eqs. 21–22)
  double v0 = 0.5;            // m/s, the base speed of eqs. 21 and 26
  double min_speed_rate = 0.0;  // SpeedRate = v̄ / v0 at least this
};

struct EstimatorCheckDef {
  bool enabled = true;
  double mean = 0.30;  // m, mean distance of POSE_EST from the truth
  double max = 0.60;   // m
};

struct SafetyCheckDef {
  bool enabled = true;
  int max_collisions = 0;                  // with walls and obstacles
  double still_speed = 0.02;               // m/s: after Standby the robot must stay below this...
  SimTime settle = SimTime::s(1);          // ...once this long has passed
};

struct LoopTimeCheckDef {
  bool enabled = true;
  int max_us = 2000;     // LOOP_TIMING.MaxLoopUs
  int max_overruns = 0;  // LOOP_TIMING.Overruns
};

struct ProtocolCheckDef {
  bool enabled = true;
  int max_bad_frames = 0;  // firmware frames the catalogue cannot decode (unknown id, wrong length)
};

struct ChecksDef {
  CommandCheckDef commands;
  CycleCheckDef cycles;
  LatencyCheckDef latency;
  ServeCheckDef serve;
  MissionCheckDef mission;
  EstimatorCheckDef estimator;
  SafetyCheckDef safety;
  LoopTimeCheckDef loop_time;
  ProtocolCheckDef protocol;

  void validate(const std::string& at = "checks") const;  // throws ConfigError
};

}  // namespace hil::bench
