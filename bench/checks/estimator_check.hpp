#pragma once
// The estimator: the firmware's pose estimate (POSE_EST) against the truth and against the
// bench's own reference estimator (bench/reference_estimator.hpp), fed the same sensor frames.
// Its budgets as a scenario sets them (`checks: {estimator: …}`), listed once in describe(); the
// check itself is in estimator_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct EstimatorCheckDef {
  static constexpr const char* kName = "estimator";
  static constexpr const char* kAbout = "the firmware's pose estimate near the truth and near what the sensors allow";

  bool enabled = true;
  // Defaults from the unmutated reference firmware on the shipped scenarios, seeds 1–10 (40 runs),
  // each with its margin over the worst value measured there.
  // Absolute budgets, against the truth alone: gross failures. The position mean is bounded by
  // what the sensors allow — the GNSS bias (0.15 m per axis, 60 s) alone puts the reference
  // estimator at up to 0.36 m — so its budget is that worst reference mean × 1.25.
  double mean = 0.45;          // m, mean distance of POSE_EST from the truth
  double max = 0.60;           // m (worst measured 0.50 m, the reference's too)
  double heading_mean = 0.02;  // rad, mean heading error (worst measured 0.0114 rad; × 1.75)
  double heading_max = 0.05;   // rad (worst measured 0.023 rad; × 2: the largest of ~10⁴ samples is noisy)
  // Budgets relative to the reference estimator, firmware ≤ ratio × reference + margin: the
  // firmware's own share of the error. Worst measured: position reference + 0.015 m (× 1.16),
  // heading reference × 1.2 + 0.0001 rad; these leave 0.024 m and 0.005 rad beyond that.
  double ratio = 1.2;
  double margin = 0.02;           // m, on the mean position error
  double heading_ratio = 1.2;
  double heading_margin = 0.005;  // rad, on the mean heading error
  // Short horizon: the estimate's motion over consecutive windows against the true motion. The
  // firmware's filter (GNSS R = 3 m², Q = 1e-3 per 5 ms) lets some GNSS noise through: worst
  // measured 0.042 m against the reference's 0.018–0.024 m; the budget leaves 0.03 m beyond it.
  SimTime window = SimTime::s(1);
  double motion_ratio = 2.0;
  double motion_margin = 0.03;  // m, on the RMS motion error

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("mean", mean, "m", "mean distance of POSE_EST from the truth");
    a.field("max", max, "m", "its largest distance");
    a.field("heading_mean", heading_mean, "rad", "mean heading error of POSE_EST after boot");
    a.field("heading_max", heading_max, "rad", "its largest heading error");
    a.field("ratio", ratio, "", "mean position error at most ratio × the reference estimator's + margin");
    a.field("margin", margin, "m", "added to ratio × the reference's mean position error");
    a.field("heading_ratio", heading_ratio, "", "mean heading error at most heading_ratio × the reference's + heading_margin");
    a.field("heading_margin", heading_margin, "rad", "added to heading_ratio × the reference's mean heading error");
    a.field("window", window, "", "the short horizon: motion compared over consecutive windows this long");
    a.field("motion_ratio", motion_ratio, "", "RMS motion error at most motion_ratio × the reference's + motion_margin");
    a.field("motion_margin", motion_margin, "m", "added to motion_ratio × the reference's RMS motion error");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const EstimatorCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
