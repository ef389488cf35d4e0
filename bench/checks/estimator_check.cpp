// Estimator accuracy: each POSE_EST against the plant's truth at the stop it arrived in, once the
// firmware has booted (FW_STATE past Boot); mean and max position error, max heading error.
#include <cmath>
#include <cstdio>

#include "bench/checks/estimator_check.hpp"

#include "bench/checks/metrics.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

namespace hil::bench {
namespace {

class EstimatorCheck final : public Check {
 public:
  explicit EstimatorCheck(const EstimatorCheckDef& def) : def_(def) {
    r_.name = "estimator";
    char b[96];
    std::snprintf(b, sizeof b, "pose error mean <= %.3f m, max <= %.3f m", def.mean, def.max);
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    const bool booted = o.firmware.state && o.firmware.state->state >= FirmwareState::State::Scan;  // Scan or later
    for (const DecodedFrame& d : o.from_firmware) {
      const auto pose = d.as<fwif::views::PoseEst>();
      if (!pose || !booted) continue;
      const Eigen::Vector2d est{pose->x, pose->y};
      const double e = (est - o.truth.chassis.pose.position).norm();
      const double h = std::fabs(std::remainder(pose->heading - o.truth.chassis.pose.heading, 2.0 * kPi));
      sum_ += e;
      ++n_;
      heading_max_ = std::fmax(heading_max_, h);
      if (e > max_) {
        max_ = e;
        max_at_ = o.t;
      }
      if (e > def_.max && !flagged_) {
        flagged_ = true;
        char b[96];
        std::snprintf(b, sizeof b, "pose error %.3f m", e);
        fail(r_, o.t, b, d.frame);
      }
    }
  }

  CheckResult finish(SimTime end, bool) override {
    const double mean = n_ ? sum_ / static_cast<double>(n_) : 0.0;
    if (n_ == 0) fail(r_, end, "no pose estimate after boot");
    char b[160];
    if (mean > def_.mean) {
      std::snprintf(b, sizeof b, "mean pose error %.3f m", mean);
      fail(r_, end, b);
    }
    std::snprintf(b, sizeof b, "%llu estimates: mean %.3f m, max %.3f m (at %s), heading max %.4f rad",
                  static_cast<unsigned long long>(n_), mean, max_, formatSeconds(max_at_).c_str(), heading_max_);
    r_.summary = b;
    r_.metrics = {{"samples", static_cast<double>(n_)},
                  {std::string(metric::kPoseErrorMean.name), mean},
                  {std::string(metric::kPoseErrorMax.name), max_},
                  {"heading_max_rad", heading_max_}};
    return r_;
  }

 private:
  EstimatorCheckDef def_;
  CheckResult r_;
  bool flagged_ = false;
  double sum_ = 0.0, max_ = 0.0, heading_max_ = 0.0;
  std::uint64_t n_ = 0;
  SimTime max_at_;
};

}  // namespace

void EstimatorCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(mean > 0.0 && max >= mean, "max", "needs 0 < mean <= max");
}

std::unique_ptr<Check> makeCheck(const EstimatorCheckDef& def, const CheckContext&) {
  return std::make_unique<EstimatorCheck>(def);
}

}  // namespace hil::bench
