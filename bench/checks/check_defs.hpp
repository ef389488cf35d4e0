#pragma once
// The budgets of the bench's checks, as a scenario sets them (`checks:` in the YAML). Each
// check can be switched off with `enabled: false`. Units in the comments; each struct lists its
// keys in describe() (common/config_archive.hpp).

#include <string>

#include "common/sim_time.hpp"

namespace hil::bench {

struct CommandCheckDef {
  bool enabled = true;
  double max_rpm = 200.0;       // |wheel target| allowed (the motors' top speed)
  double max_yaw_accel = 6.0;   // rad/s², angular acceleration implied by successive commands

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_rpm", max_rpm, "rpm", "largest wheel target, either sign");
    a.field("max_yaw_accel", max_yaw_accel, "rad/s²", "angular acceleration implied by successive commands");
  }
};

struct CycleCheckDef {
  bool enabled = true;
  SimTime tolerance = SimTime::ms(1);       // allowed deviation of each interval from the DBC cycle time
  SimTime heartbeat_gap = SimTime::ms(250); // longest silence of FW_STATE, or a skipped heartbeat count

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("tolerance", tolerance, "", "allowed deviation of each interval from the DBC's GenMsgCycleTime");
    a.field("heartbeat_gap", heartbeat_gap, "", "longest silence of FW_STATE");
  }
};

struct LatencyCheckDef {
  bool enabled = true;
  SimTime max = SimTime::ms(10);  // sensor frame → the firmware's next wheel command

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max", max, "", "sensor frame → the firmware's next wheel command");
  }
};

struct ServeCheckDef {
  bool enabled = true;
  double clearing_radius = 1.0;          // m: serving starts only this close to the clearing point
  bool require_full = false;             // true: only with a full track (else a trip may end short)
  SimTime max_duration = SimTime::s(20); // one serve, start to stop
  SimTime empty_running = SimTime::s(3); // feed rod running on an empty storage, at most
  SimTime resume_within = SimTime::s(15);// collecting again after a serve while balls remain

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("clearing_radius", clearing_radius, "m", "serving starts only this close to the clearing point");
    a.field("require_full", require_full, "", "true: only with a full track");
    a.field("max_duration", max_duration, "", "one serve, start to stop");
    a.field("empty_running", empty_running, "", "feed rod running on an empty storage, at most");
    a.field("resume_within", resume_within, "", "collecting again after a serve while balls remain");
  }
};

struct MissionCheckDef {
  bool enabled = true;
  int collected = -1;         // balls that must be collected; -1: all
  int cleared = -1;           // balls that must land in the bin; -1: all
  bool t_limit = true;        // require t < T_limit = 2 s_p / v0 (eqs. 21–22)
  double v0 = 0.5;            // m/s, the base speed of eqs. 21 and 26
  double min_speed_rate = 0.0;  // SpeedRate = v̄ / v0 at least this

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("collected", collected, "balls", "that must be collected; -1: all");
    a.field("cleared", cleared, "balls", "that must land in the bin; -1: all");
    a.field("t_limit", t_limit, "", "require t < T_limit = 2 s_p / v0 (eqs. 21–22)");
    a.field("v0", v0, "m/s", "the base speed of eqs. 21 and 26");
    a.field("min_speed_rate", min_speed_rate, "", "SpeedRate = v̄ / v0 at least this");
  }
};

struct EstimatorCheckDef {
  bool enabled = true;
  double mean = 0.30;  // m, mean distance of POSE_EST from the truth
  double max = 0.60;   // m

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("mean", mean, "m", "mean distance of POSE_EST from the truth");
    a.field("max", max, "m", "its largest distance");
  }
};

struct SafetyCheckDef {
  bool enabled = true;
  int max_collisions = 0;                  // with walls and obstacles
  double still_speed = 0.02;               // m/s: after Standby the robot must stay below this...
  SimTime settle = SimTime::s(1);          // ...once this long has passed

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_collisions", max_collisions, "", "with walls and obstacles");
    a.field("still_speed", still_speed, "m/s", "after Standby the robot must stay below this…");
    a.field("settle", settle, "", "… once this long has passed");
  }
};

struct LoopTimeCheckDef {
  bool enabled = true;
  int max_us = 2000;     // LOOP_TIMING.MaxLoopUs
  int max_overruns = 0;  // LOOP_TIMING.Overruns

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_us", max_us, "us", "LOOP_TIMING.MaxLoopUs");
    a.field("max_overruns", max_overruns, "", "LOOP_TIMING.Overruns");
  }
};

struct ProtocolCheckDef {
  bool enabled = true;
  int max_bad_frames = 0;  // firmware frames the catalogue cannot decode (unknown id, wrong length)

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_bad_frames", max_bad_frames, "", "firmware frames the catalogue cannot decode");
  }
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

  // The keys of `checks`: what each check decides is in docs/scenario.md.
  template <class A>
  void describe(A& a) {
    a.section("commands", commands, "every wheel command within the motors' limits");
    a.section("cycles", cycles, "periodic firmware messages on time, a steady heartbeat");
    a.section("latency", latency, "a wheel command soon after each sensor frame");
    a.section("serve", serve, "serves where, when and as long as they should be");
    a.section("mission", mission, "balls collected and cleared in time (the paper's eqs. 21–27)");
    a.section("estimator", estimator, "the firmware's pose estimate near the truth");
    a.section("safety", safety, "no collisions; still after Standby");
    a.section("loop_time", loop_time, "the firmware's own loop timing");
    a.section("protocol", protocol, "frames the catalogue can decode");
  }

  void validate(const std::string& at = "checks") const;  // throws ConfigError
};

}  // namespace hil::bench
