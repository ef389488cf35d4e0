#pragma once
// Safety: no collisions; still after Standby. Its budgets as a scenario sets them (`checks: {safety: …}`), listed once in
// describe(); the check itself is in safety_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct SafetyCheckDef {
  static constexpr const char* kName = "safety";
  static constexpr const char* kAbout = "no collisions; still after Standby";

  bool enabled = true;
  int max_collisions = 0;                  // with walls and obstacles
  double still_speed = 0.02;               // m/s: after Standby the robot must stay below this...
  double still_yaw_rate = 0.02;            // rad/s: ...and turn slower than this...
  SimTime settle = SimTime::s(1);          // ...once this long has passed

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_collisions", max_collisions, "", "with walls and obstacles");
    a.field("still_speed", still_speed, "m/s", "after Standby the robot must stay below this…");
    a.field("still_yaw_rate", still_yaw_rate, "rad/s", "… and turn slower than this …");
    a.field("settle", settle, "", "… once this long has passed");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const SafetyCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
