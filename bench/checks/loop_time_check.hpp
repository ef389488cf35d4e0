#pragma once
// Loop time: the firmware's own loop timing report. Its budgets as a scenario sets them (`checks: {loop_time: …}`), listed once in
// describe(); the check itself is in loop_time_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct LoopTimeCheckDef {
  static constexpr const char* kName = "loop_time";
  static constexpr const char* kAbout = "the firmware's own loop timing";
  static constexpr bool kFramesOnly = true;  // judges the frames alone: an offline re-check needs no truth

  bool enabled = true;
  int max_us = 2000;     // LOOP_TIMING.MaxLoopUs
  int max_overruns = 0;  // LOOP_TIMING.Overruns

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_us", max_us, "us", "LOOP_TIMING.MaxLoopUs");
    a.field("max_overruns", max_overruns, "", "LOOP_TIMING.Overruns");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const LoopTimeCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
