#pragma once
// The mission: balls collected and cleared in time (the paper's eqs. 21–27). Its budgets as a scenario sets them (`checks: {mission: …}`), listed once in
// describe(); the check itself is in mission_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct MissionCheckDef {
  static constexpr const char* kName = "mission";
  static constexpr const char* kAbout = "balls collected and cleared in time (the paper's eqs. 21–27)";

  bool enabled = true;
  int collected = -1;         // balls that must be collected; -1: all
  int cleared = -1;           // balls that must land in the bin; -1: all
  bool t_limit = true;        // require t < T_limit = 2 s_p / v0 (eqs. 21–22)
  double v0 = 0.5;            // m/s, the base speed of eqs. 21 and 26
  double min_speed_rate = 0.5;  // SpeedRate = v̄ / v0 at least this (half of v0 by default)

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("collected", collected, "balls", "that must be collected; -1: all");
    a.field("cleared", cleared, "balls", "that must land in the bin; -1: all");
    a.field("t_limit", t_limit, "", "require t < T_limit = 2 s_p / v0 (eqs. 21–22)");
    a.field("v0", v0, "m/s", "the base speed of eqs. 21 and 26");
    a.field("min_speed_rate", min_speed_rate, "", "SpeedRate = v̄ / v0 at least this");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const MissionCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
