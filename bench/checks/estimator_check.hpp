#pragma once
// The estimator: the firmware's pose estimate against the truth. Its budgets as a scenario sets them (`checks: {estimator: …}`), listed once in
// describe(); the check itself is in estimator_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct EstimatorCheckDef {
  static constexpr const char* kName = "estimator";
  static constexpr const char* kAbout = "the firmware's pose estimate near the truth";

  bool enabled = true;
  double mean = 0.30;  // m, mean distance of POSE_EST from the truth
  double max = 0.60;   // m

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("mean", mean, "m", "mean distance of POSE_EST from the truth");
    a.field("max", max, "m", "its largest distance");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const EstimatorCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
