// Estimator accuracy: each POSE_EST once the firmware has booted (FW_STATE past Boot) against the
// plant's truth at the stop it arrived in, and the reference estimator's pose at the same stop
// against the same truth. Judged: mean and max position and heading error (absolute budgets);
// the mean position and heading error relative to the reference's; and the RMS error of the
// estimate's motion over consecutive windows (a filter that chases GNSS noise moves when the
// robot does not), relative to the reference's.
#include <cmath>
#include <cstdio>
#include <optional>

#include "bench/checks/estimator_check.hpp"

#include "bench/checks/metrics.hpp"
#include "bench/reference_estimator.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

namespace hil::bench {
namespace {

// Mean and largest of one error, with when the largest was seen.
struct ErrorStat {
  double sum = 0.0, max = 0.0;
  std::uint64_t n = 0;
  SimTime max_at;
  void add(double e, SimTime t) {
    sum += e;
    ++n;
    if (e > max) {
      max = e;
      max_at = t;
    }
  }
  double mean() const { return n ? sum / static_cast<double>(n) : 0.0; }
};

// RMS of the motion errors over the windows.
struct MotionStat {
  double sum_sq = 0.0;
  std::uint64_t n = 0;
  void add(double e) {
    sum_sq += e * e;
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0; }
};

double headingError(double estimate, double truth) { return std::fabs(wrapAngle(estimate - truth)); }

class EstimatorCheck final : public Check {
 public:
  EstimatorCheck(const EstimatorCheckDef& def, const CheckContext& context)
      : def_(def), reference_(ReferenceSensors::from(context.plant, context.sensors), context.catalogue) {
    r_.name = "estimator";
    char b[320];
    std::snprintf(b, sizeof b,
                  "pose error mean <= %.3f m and <= %.2f x reference + %.3f m, max <= %.3f m; heading error mean <= %.3f rad "
                  "and <= %.2f x reference + %.3f rad, max <= %.3f rad; %s motion RMS <= %.2f x reference + %.3f m",
                  def.mean, def.ratio, def.margin, def.max, def.heading_mean, def.heading_ratio, def.heading_margin,
                  def.heading_max, formatSeconds(def.window).c_str(), def.motion_ratio, def.motion_margin);
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    reference_.observe(o.t, o.to_firmware);  // every stop, boot included: the filter must settle as the firmware's does
    const bool booted = o.firmware.state && o.firmware.state->state >= FirmwareState::State::Scan;  // Scan or later
    for (const DecodedFrame& d : o.from_firmware) {
      const auto pose = d.as<fwif::views::PoseEst>();
      if (pose && booted) judge(o, {{pose->x, pose->y}, pose->heading}, d.frame);
    }
  }

  CheckResult finish(SimTime end, bool) override {
    if (position_.n == 0) fail(r_, end, "no pose estimate after boot");
    judgeMean(end, "mean pose error", position_.mean(), def_.mean, "m");
    judgeMean(end, "mean heading error", heading_.mean(), def_.heading_mean, "rad");
    // Relative budgets over the estimates the reference could be compared at (it starts with its
    // first GNSS fix and heading).
    std::string reference_note;
    if (ref_position_.n > 0) {
      judgeRelative(end, "mean pose error", paired_position_.mean(), ref_position_.mean(), def_.ratio, def_.margin, "m");
      judgeRelative(end, "mean heading error", paired_heading_.mean(), ref_heading_.mean(), def_.heading_ratio,
                    def_.heading_margin, "rad");
      if (ref_position_.n < position_.n)
        reference_note = "; reference compared at " + std::to_string(ref_position_.n) + " of them";
    } else {
      reference_note = "; no reference estimate (no GNSS fix or heading): relative budgets not judged";
    }
    if (motion_.n > 0)
      judgeRelative(end, "motion RMS error", motion_.rms(), ref_motion_.rms(), def_.motion_ratio, def_.motion_margin, "m");
    else
      reference_note += "; no complete window: motion not judged";
    char b[480];
    std::snprintf(b, sizeof b,
                  "%llu estimates: mean %.3f m, max %.3f m (at %s), heading mean %.4f rad, max %.4f rad (at %s); "
                  "%llu windows: motion RMS %.3f m; reference: mean %.3f m, heading mean %.4f rad, motion RMS %.3f m%s",
                  static_cast<unsigned long long>(position_.n), position_.mean(), position_.max,
                  formatSeconds(position_.max_at).c_str(), heading_.mean(), heading_.max,
                  formatSeconds(heading_.max_at).c_str(), static_cast<unsigned long long>(motion_.n), motion_.rms(),
                  ref_position_.mean(), ref_heading_.mean(), ref_motion_.rms(), reference_note.c_str());
    r_.summary = b;
    r_.metrics = {{"samples", static_cast<double>(position_.n)},
                  {std::string(metric::kPoseErrorMean.name), position_.mean()},
                  {std::string(metric::kPoseErrorMax.name), position_.max},
                  {"heading_mean_rad", heading_.mean()},
                  {"heading_max_rad", heading_.max},
                  {"windows", static_cast<double>(motion_.n)},
                  {"motion_rms_m", motion_.rms()},
                  {"ref_mean_m", ref_position_.mean()},
                  {"ref_max_m", ref_position_.max},
                  {"ref_heading_mean_rad", ref_heading_.mean()},
                  {"ref_heading_max_rad", ref_heading_.max},
                  {"ref_motion_rms_m", ref_motion_.rms()}};
    return r_;
  }

 private:
  // Where the firmware, the reference and the truth were at a window's start.
  struct Anchor {
    SimTime t;
    Eigen::Vector2d firmware, reference, truth;
  };

  void judge(const Observation& o, const Pose2& est, const fwif::CanFrame* frame) {
    const Pose2& truth = o.truth.chassis.pose;
    const double e = (est.position - truth.position).norm();
    const double h = headingError(est.heading, truth.heading);
    position_.add(e, o.t);
    heading_.add(h, o.t);
    flagOnce(position_flagged_, e > def_.max, o.t, "pose error %.3f m", e, frame);
    flagOnce(heading_flagged_, h > def_.heading_max, o.t, "heading error %.4f rad", h, frame);
    if (!reference_.started()) return;
    const Pose2 ref = reference_.pose();
    paired_position_.add(e, o.t);
    paired_heading_.add(h, o.t);
    ref_position_.add((ref.position - truth.position).norm(), o.t);
    ref_heading_.add(headingError(ref.heading, truth.heading), o.t);
    const Anchor now{o.t, est.position, ref.position, truth.position};
    if (!anchor_) {
      anchor_ = now;
    } else if (o.t - anchor_->t >= def_.window) {
      const Eigen::Vector2d true_motion = now.truth - anchor_->truth;
      motion_.add((now.firmware - anchor_->firmware - true_motion).norm());
      ref_motion_.add((now.reference - anchor_->reference - true_motion).norm());
      anchor_ = now;
    }
  }

  void flagOnce(bool& flagged, bool exceeded, SimTime t, const char* format, double value, const fwif::CanFrame* frame) {
    if (!exceeded || flagged) return;
    flagged = true;
    char b[96];
    std::snprintf(b, sizeof b, format, value);
    fail(r_, t, b, frame);
  }

  void judgeMean(SimTime end, const char* what, double value, double budget, const char* unit) {
    if (value <= budget) return;
    char b[128];
    std::snprintf(b, sizeof b, "%s %.4f %s beyond %.4f %s", what, value, unit, budget, unit);
    fail(r_, end, b);
  }

  void judgeRelative(SimTime end, const char* what, double value, double reference, double ratio, double margin,
                     const char* unit) {
    const double budget = ratio * reference + margin;
    if (value <= budget) return;
    char b[160];
    std::snprintf(b, sizeof b, "%s %.4f %s beyond %.2f x the reference's %.4f + %.4f = %.4f %s", what, value, unit, ratio,
                  reference, margin, budget, unit);
    fail(r_, end, b);
  }

  EstimatorCheckDef def_;
  ReferenceEstimator reference_;
  CheckResult r_;
  bool position_flagged_ = false, heading_flagged_ = false;
  ErrorStat position_, heading_;                  // every estimate after boot
  ErrorStat paired_position_, paired_heading_;    // those the reference was there for
  ErrorStat ref_position_, ref_heading_;
  MotionStat motion_, ref_motion_;
  std::optional<Anchor> anchor_;
};

}  // namespace

void EstimatorCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(mean > 0.0 && max >= mean, "max", "needs 0 < mean <= max");
  v.check(heading_mean > 0.0 && heading_max >= heading_mean && heading_max <= kPi, "heading_max",
          "needs 0 < heading_mean <= heading_max <= π");
  v.check(ratio >= 1.0, "ratio", "must be >= 1 (the reference is the yardstick, not a target to beat)", ratio);
  v.check(margin >= 0.0, "margin", "must be >= 0", margin);
  v.check(heading_ratio >= 1.0, "heading_ratio", "must be >= 1", heading_ratio);
  v.check(heading_margin >= 0.0, "heading_margin", "must be >= 0", heading_margin);
  v.check(window > SimTime::zero(), "window", "must be > 0");
  v.check(motion_ratio >= 1.0, "motion_ratio", "must be >= 1", motion_ratio);
  v.check(motion_margin >= 0.0, "motion_margin", "must be >= 0", motion_margin);
}

std::unique_ptr<Check> makeCheck(const EstimatorCheckDef& def, const CheckContext& context) {
  return std::make_unique<EstimatorCheck>(def, context);
}

}  // namespace hil::bench
