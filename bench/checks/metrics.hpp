#pragma once
// The check metrics that are read back by name — a campaign compares them with the golden
// run's to tell masked from degraded — named once here, for the checks that produce them and
// the readers that expect them.

#include <string>
#include <string_view>

namespace hil::bench {

struct MetricKey {
  std::string_view check;  // the check's name in the report
  std::string_view name;   // the metric's name within the check
  std::string path() const { return std::string(check) + "." + std::string(name); }  // "mission.t_s"
};

namespace metric {
inline constexpr MetricKey kMissionTime{"mission", "t_s"};          // s, start to the last ball cleared
inline constexpr MetricKey kBallsCleared{"mission", "cleared"};     // balls in the bin
inline constexpr MetricKey kSpeedRate{"mission", "speed_rate"};     // v̄ / v0 (eq. 26)
inline constexpr MetricKey kPoseErrorMean{"estimator", "mean_m"};   // m
inline constexpr MetricKey kPoseErrorMax{"estimator", "max_m"};     // m
}  // namespace metric

}  // namespace hil::bench
