// The ball map, judged in the robot's own frame: each confirmed MAP_BALL entry seen within
// max_age is placed relative to the firmware's pose estimate (the latest POSE_EST, sent in the
// same cycle) and compared with the true balls placed relative to the true pose. What makes the
// robot reach a ball is where it believes the ball is relative to where it believes it is; the
// estimator's own slowly varying error (position and heading) cancels out of that difference,
// and the estimator check judges it separately. Tolerances grow with the entry's range, as
// stereo depth error does. An entry with no true ball within the ghost radius — on the floor, or
// captured within max_age — is a ghost; the others give the error: each against its tolerance,
// the mean, the mean error vector, whose length is a bias that no averaging removes, and the
// slope of the error against the ball's offset, forward and left: a map stretched or shrunk.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "bench/checks/map_check.hpp"

#include "common/error.hpp"
#include "common/pose.hpp"

namespace hil::bench {
namespace {

// The true ball nearest to where the firmware places an entry, both in the robot's frame.
struct Nearest {
  double distance = INFINITY;        // m
  Eigen::Vector2d error{0.0, 0.0};   // m, entry − ball, robot frame (x forward, y left)
  bool on_floor = false;             // false: a ball captured recently, or none at all
  plant::BallId ball = plant::kNoBall;
};

// The least-squares slope, with an intercept, of one error component against the true ball's
// offset along the same axis of the robot's frame. A map that stretches or shrinks what the
// camera sees (a wrong focal length or baseline, a distortion applied instead of removed) has a
// slope that no averaging removes; noise, and a constant bias (judged on its own), have none.
// The offset is the true one: regressed on the seen offset, plain noise would make a slope.
struct ScaleFit {
  double n = 0.0;                                        // judged entries
  double sum_b = 0.0, sum_e = 0.0;                       // m: offsets, errors
  double sum_bb = 0.0, sum_be = 0.0;                     // m²
  void add(double b, double e) {
    n += 1.0;
    sum_b += b;
    sum_e += e;
    sum_bb += b * b;
    sum_be += b * e;
  }
  // m, the standard deviation of the offsets
  double spread() const {
    if (n == 0.0) return 0.0;
    const double mean = sum_b / n;
    return std::sqrt(std::max(0.0, sum_bb / n - mean * mean));
  }
  // m of error per m of offset; only meaningful once the offsets spread (kScaleMinSpread)
  double slope() const { return (n * sum_be - sum_b * sum_e) / (n * sum_bb - sum_b * sum_b); }
};

// A slope from fewer entries, or from offsets bunched closer than this, is mostly noise: the
// reference's slopes over 100 or more entries spread 0.3 m or more stay within ±0.02.
constexpr double kScaleMinEntries = 100;  // judged entries
constexpr double kScaleMinSpread = 0.3;   // m, sd of the balls' offsets along the axis

struct Capture {
  SimTime t;
  Eigen::Vector2d where;  // m, world
};

class MapCheck final : public Check {
 public:
  explicit MapCheck(const MapCheckDef& def) : def_(def) {
    r_.name = "map";
    char b[200];
    std::snprintf(b, sizeof b,
                  "confirmed entries seen within %s, at range r: none without a true ball within %.2f m + %.2f r; error <= %.2f m + "
                  "%.2f r, mean <= %.3f m, bias <= %.3f m, scale error <= %.3f",
                  formatSeconds(def.max_age).c_str(), def.ghost_radius, def.ghost_per_m, def.max, def.max_per_m, def.mean, def.bias, def.scale);
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    for (const plant::PlantEvent& e : o.events)
      if (e.kind == plant::EventKind::BallCaptured) captures_.push_back({e.time, e.where});
    std::erase_if(captures_, [&](const Capture& c) { return o.t - c.t > def_.max_age; });
    for (const DecodedFrame& d : o.from_firmware) {
      if (const auto pose = d.as<fwif::views::PoseEst>()) {
        estimate_ = Pose2{{pose->x, pose->y}, pose->heading};
      } else if (const auto entry = d.as<fwif::views::MapBall>()) {
        ++reports_;
        entries_max_ = std::max(entries_max_, static_cast<int>(entry->count));
        if (estimate_ && entry->count > 0 && entry->confirmed && entry->age <= def_.max_age.toSeconds())
          judge(o, *entry, d.frame);
      }
    }
  }

  CheckResult finish(SimTime end, bool) override {
    const double n = static_cast<double>(judged_);
    const double mean = judged_ ? error_sum_ / n : 0.0;
    const Eigen::Vector2d bias = judged_ ? Eigen::Vector2d(bias_sum_ / n) : Eigen::Vector2d::Zero();
    char b[240];
    if (mean > def_.mean) {
      std::snprintf(b, sizeof b, "mean map error %.3f m", mean);
      fail(r_, end, b);
    }
    if (bias.norm() > def_.bias) {
      std::snprintf(b, sizeof b, "map bias %.3f m (%.3f m forward, %.3f m left of the true balls, robot frame)", bias.norm(),
                    bias.x(), bias.y());
      fail(r_, end, b);
    }
    const std::string depth_scale = judgeScale(depth_, "depth", "in range", end);
    const std::string lateral_scale = judgeScale(lateral_, "lateral", "across the view", end);
    if (reports_ == 0) {
      r_.summary = "not judged: no MAP_BALL from the firmware";
    } else if (judged_ == 0 && ghosts_ == 0) {
      r_.summary = std::to_string(reports_) + " MAP_BALL, not judged: no confirmed entry seen within " + formatSeconds(def_.max_age);
    } else {
      std::snprintf(b, sizeof b,
                    "%llu MAP_BALL (up to %d entries): %llu confirmed judged, %llu ghosts; error mean %.3f m, max %.3f m (at %s), "
                    "worst %.0f %% of its tolerance, bias %.3f m",
                    static_cast<unsigned long long>(reports_), entries_max_, static_cast<unsigned long long>(judged_),
                    static_cast<unsigned long long>(ghosts_), mean, max_, formatSeconds(max_at_).c_str(), 100.0 * worst_share_,
                    bias.norm());
      r_.summary = b;
      r_.summary += "; scale error " + depth_scale + ", " + lateral_scale;
    }
    r_.metrics = {{"reports", static_cast<double>(reports_)}, {"entries_max", entries_max_},
                  {"judged", n},                              {"ghosts", static_cast<double>(ghosts_)},
                  {"mean_m", mean},                           {"max_m", max_},
                  {"bias_m", bias.norm()},                    {"nearest_max_m", nearest_max_},
                  {"worst_share", worst_share_}};
    if (judgeable(depth_)) r_.metrics["depth_scale"] = depth_.slope();
    if (judgeable(lateral_)) r_.metrics["lateral_scale"] = lateral_.slope();
    return r_;
  }

 private:
  static bool judgeable(const ScaleFit& fit) { return fit.n >= kScaleMinEntries && fit.spread() >= kScaleMinSpread; }

  // Judges one axis's scale error; returns it in words for the summary ("-0.055 lateral", or
  // why it was not judged).
  std::string judgeScale(const ScaleFit& fit, const char* axis, const char* across, SimTime end) {
    char b[200];
    if (fit.n < kScaleMinEntries) {
      std::snprintf(b, sizeof b, "%s not judged (%.0f entries, fewer than %.0f)", axis, fit.n, kScaleMinEntries);
      return b;
    }
    if (fit.spread() < kScaleMinSpread) {
      std::snprintf(b, sizeof b, "%s not judged (offsets spread %.2f m, less than %.1f m)", axis, fit.spread(), kScaleMinSpread);
      return b;
    }
    if (std::fabs(fit.slope()) > def_.scale) {
      std::snprintf(b, sizeof b, "map %s scale error %+.3f m/m: the map is %s by %.1f %% %s (%.0f entries)", axis, fit.slope(),
                    fit.slope() < 0.0 ? "shrunk" : "stretched", 100.0 * std::fabs(fit.slope()), across, fit.n);
      fail(r_, end, b);
    }
    std::snprintf(b, sizeof b, "%+.3f %s", fit.slope(), axis);
    return b;
  }

  Nearest nearest(const Eigen::Vector2d& seen, const Observation& o) const {
    const Pose2& truth = o.truth.chassis.pose;
    Nearest best;
    const auto consider = [&](const Eigen::Vector2d& world, bool on_floor, plant::BallId id) {
      const Eigen::Vector2d e = seen - truth.toBody(world);
      if (e.norm() < best.distance) best = {e.norm(), e, on_floor, id};
    };
    for (const plant::FloorBall& f : o.truth.floor) consider(f.position, true, f.id);
    for (const Capture& c : captures_) consider(c.where, false, plant::kNoBall);
    return best;
  }

  void judge(const Observation& o, const fwif::views::MapBall& entry, const fwif::CanFrame* frame) {
    const Eigen::Vector2d seen = estimate_->toBody({entry.x, entry.y});  // where the firmware believes it is, from itself
    const Nearest n = nearest(seen, o);
    const double range = seen.norm();
    const double ghost_radius = def_.ghost_radius + def_.ghost_per_m * range;
    char b[240];
    if (n.distance > ghost_radius) {
      ++ghosts_;
      char nearest_text[48] = "none on the floor";
      if (std::isfinite(n.distance)) std::snprintf(nearest_text, sizeof nearest_text, "nearest %.2f m", n.distance);
      std::snprintf(b, sizeof b,
                    "ghost: entry %d at (%.3f, %.3f) m, %.2f m ahead and %.2f m left of the estimated pose, has no true ball "
                    "within %.2f m (%s)",
                    static_cast<int>(entry.index), entry.x, entry.y, seen.x(), seen.y(), ghost_radius, nearest_text);
      fail(r_, o.t, b, frame);
      return;
    }
    nearest_max_ = std::max(nearest_max_, n.distance);
    if (!n.on_floor) return;  // the ball was taken since it was last seen: no position to compare
    ++judged_;
    const Eigen::Vector2d ball = seen - n.error;  // m, the true ball relative to the true pose
    depth_.add(ball.x(), n.error.x());
    lateral_.add(ball.y(), n.error.y());
    error_sum_ += n.distance;
    bias_sum_ += n.error;
    if (n.distance > max_) {
      max_ = n.distance;
      max_at_ = o.t;
    }
    const double allowed = def_.max + def_.max_per_m * range;
    worst_share_ = std::max(worst_share_, n.distance / allowed);
    if (n.distance > allowed && !max_flagged_) {
      max_flagged_ = true;
      std::snprintf(b, sizeof b,
                    "entry %d at (%.3f, %.3f) m, %.2f m away, is %.3f m from ball %u relative to the robot (%.3f m forward, %.3f m "
                    "left; allowed %.3f m)",
                    static_cast<int>(entry.index), entry.x, entry.y, range, n.distance, static_cast<unsigned>(n.ball), n.error.x(),
                    n.error.y(), allowed);
      fail(r_, o.t, b, frame);
    }
  }

  MapCheckDef def_;
  CheckResult r_;
  std::optional<Pose2> estimate_;  // the latest POSE_EST
  std::vector<Capture> captures_;  // within max_age
  std::uint64_t reports_ = 0, judged_ = 0, ghosts_ = 0;
  int entries_max_ = 0;
  double error_sum_ = 0.0, max_ = 0.0, nearest_max_ = 0.0, worst_share_ = 0.0;  // worst error / its tolerance
  Eigen::Vector2d bias_sum_{0.0, 0.0};
  ScaleFit depth_, lateral_;  // forward error against forward offset; left against left
  bool max_flagged_ = false;
  SimTime max_at_;
};

}  // namespace

void MapCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_age > SimTime::zero(), "max_age", "must be > 0");
  v.check(ghost_radius > 0.0, "ghost_radius", "must be > 0", ghost_radius);
  v.check(ghost_per_m >= 0.0, "ghost_per_m", "must be >= 0", ghost_per_m);
  v.check(mean > 0.0, "mean", "must be > 0", mean);
  v.check(max >= mean, "max", "needs mean <= max", max);
  v.check(max_per_m >= 0.0, "max_per_m", "must be >= 0", max_per_m);
  v.check(ghost_radius >= max && ghost_per_m >= max_per_m, "ghost_radius", "an entry within the error budget cannot be a ghost: needs ghost_radius >= max and ghost_per_m >= max_per_m");
  v.check(bias > 0.0, "bias", "must be > 0", bias);
  v.check(scale > 0.0, "scale", "must be > 0", scale);
}

std::unique_ptr<Check> makeCheck(const MapCheckDef& def, const CheckContext&) { return std::make_unique<MapCheck>(def); }

}  // namespace hil::bench
