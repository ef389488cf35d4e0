#pragma once
// Cycle times: each periodic firmware message at its DBC cycle time; the heartbeat steady. Its budgets as a scenario sets them (`checks: {cycles: …}`), listed once in
// describe(); the check itself is in cycle_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct CycleCheckDef {
  static constexpr const char* kName = "cycles";
  static constexpr const char* kAbout = "periodic firmware messages on time, a steady heartbeat";
  static constexpr bool kFramesOnly = true;  // judges the frames alone: an offline re-check needs no truth

  bool enabled = true;
  SimTime tolerance = SimTime::ms(1);       // allowed deviation of each interval from the DBC cycle time
  SimTime heartbeat_gap = SimTime::ms(250); // longest silence of FW_STATE, or a skipped heartbeat count

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("tolerance", tolerance, "", "allowed deviation of each interval from the DBC's GenMsgCycleTime");
    a.field("heartbeat_gap", heartbeat_gap, "", "longest silence of FW_STATE");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const CycleCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
