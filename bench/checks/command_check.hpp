#pragma once
// Commands: every wheel target within the motors' limits, and the angular acceleration successive commands imply. Its budgets as a scenario sets them (`checks: {commands: …}`), listed once in
// describe(); the check itself is in command_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct CommandCheckDef {
  static constexpr const char* kName = "commands";
  static constexpr const char* kAbout = "every wheel command within the motors' limits";
  static constexpr bool kFramesOnly = true;  // judges the frames alone: an offline re-check needs no truth

  bool enabled = true;
  double max_rpm = 200.0;       // |wheel target| allowed (the motors' top speed)
  double max_accel = 2.0;       // m/s², forward acceleration implied by successive commands
  double max_yaw_accel = 6.0;   // rad/s², angular acceleration implied by successive commands

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_rpm", max_rpm, "rpm", "largest wheel target, either sign");
    a.field("max_accel", max_accel, "m/s²", "forward acceleration implied by successive commands");
    a.field("max_yaw_accel", max_yaw_accel, "rad/s²", "angular acceleration implied by successive commands");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const CommandCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
