#pragma once
// Latency: a wheel command soon after each sensor frame. Its budgets as a scenario sets them (`checks: {latency: …}`), listed once in
// describe(); the check itself is in latency_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct LatencyCheckDef {
  static constexpr const char* kName = "latency";
  static constexpr const char* kAbout = "a wheel command soon after each sensor frame";
  static constexpr bool kFramesOnly = true;  // judges the frames alone: an offline re-check needs no truth

  bool enabled = true;
  SimTime max = SimTime::ms(10);  // sensor frame → the firmware's next wheel command

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max", max, "", "sensor frame → the firmware's next wheel command");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const LatencyCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
