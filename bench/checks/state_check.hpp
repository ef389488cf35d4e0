#pragma once
// State truthfulness: what FW_STATE says against the plant's truth — the balls it says it holds,
// the balls it says are left, and Standby once the field is really clear (the reference firmware
// explores its scan ring once more first: about 70 s on the shipped scenarios). Its budgets as a
// scenario sets them (`checks: {state: …}`), listed once in describe(); the check is in
// state_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct StateCheckDef {
  static constexpr const char* kName = "state";
  static constexpr const char* kAbout = "FW_STATE's ball counts and Standby against the truth";

  bool enabled = true;
  SimTime stored_debounce = SimTime::ms(2500);    // BallsStored may be outside [in the track, in the robot] this long
  SimTime remaining_debounce = SimTime::s(8);     // BallsRemaining may exceed the balls on the floor this long
  int remaining_slack = 1;                        // balls BallsRemaining may exceed the floor's count by (a ball mapped twice)
  SimTime standby_within = SimTime::s(120);       // Standby at most this long after the field is clear

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("stored_debounce", stored_debounce, "",
            "BallsStored may be below the balls in the track, or above those in the robot (ramp, turntable, track, channel), this long");
    a.field("remaining_debounce", remaining_debounce, "", "BallsRemaining may exceed the balls really on the floor this long");
    a.field("remaining_slack", remaining_slack, "balls",
            "BallsRemaining may exceed the balls on the floor by this many at any time (a ball mapped twice until the robot finds one entry empty)");
    a.field("standby_within", standby_within, "", "Standby at most this long after the field is clear (no ball on the floor, held or flying)");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const StateCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
