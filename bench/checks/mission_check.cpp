// The paper's mission metrics (eqs. 21–27) from the truth: balls collected and cleared; the
// route length s_p through the balls in the order they were really collected, cut into trips at
// the serves, each trip from and back to the clearing point; the mission time t from the start
// to the last ball cleared with serving excluded; T_limit = 2 s_p / v0 and success iff t <
// T_limit; SpeedRate = v̄ / v0 with v̄ the distance driven (outside serves) over t.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bench/checks/mission_check.hpp"

#include "bench/checks/metrics.hpp"
#include "common/error.hpp"

namespace hil::bench {
namespace {

class MissionCheck final : public Check {
 public:
  explicit MissionCheck(const MissionCheckDef& def) : def_(def) {
    r_.name = "mission";
    char b[200];
    std::snprintf(b, sizeof b, "collected %s, cleared %s%s, SpeedRate >= %.2f (v0 = %.2f m/s)",
                  def.collected < 0 ? "all" : std::to_string(def.collected).c_str(),
                  def.cleared < 0 ? "all" : std::to_string(def.cleared).c_str(), def.t_limit ? ", t < T_limit = 2 s_p / v0" : "",
                  def.min_speed_rate, def.v0);
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    if (!started_) {
      started_ = true;
      balls_ = static_cast<int>(o.truth.floor.size());
      last_pos_ = o.truth.chassis.pose.position;
    }
    // The interval since the previous stop counts with the state the firmware had set then.
    const Eigen::Vector2d p = o.truth.chassis.pose.position;
    if (!serving_ && !done_) {
      driven_ += (p - last_pos_).norm();
      moving_time_ += o.t - last_t_;
    }
    last_pos_ = p;
    last_t_ = o.t;
    for (const DecodedFrame& d : o.from_firmware)
      if (d.group == fwif::Group::MechCmd) serving_ = servingCommand(d);
    for (const plant::PlantEvent& e : o.events) {
      if (e.kind == plant::EventKind::BallCaptured) {
        trip_.push_back(e.where);
        if (std::find(collected_ids_.begin(), collected_ids_.end(), e.ball) == collected_ids_.end()) collected_ids_.push_back(e.ball);
      }
      if (e.kind == plant::EventKind::BallCleared) last_cleared_ = e.time;
    }
    if (serving_ && !trip_.empty()) closeTrip();
    captured_ = static_cast<int>(collected_ids_.size());  // a ball served out of the bin and fetched again counts once
    cleared_ = o.truth.cleared;
    if (cleared_ == balls_ && balls_ > 0) done_ = true;
  }

  CheckResult finish(SimTime end, bool) override {
    if (!trip_.empty()) closeTrip();
    const double t = moving_time_.toSeconds();
    const double t_limit = 2.0 * route_ / def_.v0;
    const double mean_speed = t > 0.0 ? driven_ / t : 0.0;
    const double speed_rate = mean_speed / def_.v0;
    const int need_collected = def_.collected < 0 ? balls_ : def_.collected;
    const int need_cleared = def_.cleared < 0 ? balls_ : def_.cleared;
    if (captured_ < need_collected) fail(r_, end, std::to_string(captured_) + " of " + std::to_string(need_collected) + " balls collected");
    if (cleared_ < need_cleared) fail(r_, end, std::to_string(cleared_) + " of " + std::to_string(need_cleared) + " balls cleared");
    char b[200];
    if (def_.t_limit && balls_ > 0 && !(t < t_limit)) {
      std::snprintf(b, sizeof b, "t = %.1f s is not below T_limit = %.1f s (s_p = %.2f m)", t, t_limit, route_);
      fail(r_, end, b);
    }
    if (speed_rate < def_.min_speed_rate) {
      std::snprintf(b, sizeof b, "SpeedRate %.3f below %.3f", speed_rate, def_.min_speed_rate);
      fail(r_, end, b);
    }
    std::snprintf(b, sizeof b, "%d/%d collected, %d cleared; s_p %.2f m, t %.1f s, T_limit %.1f s, v_mean %.3f m/s, SpeedRate %.3f",
                  captured_, balls_, cleared_, route_, t, t_limit, mean_speed, speed_rate);
    r_.summary = b;
    r_.metrics = {{"balls", balls_},
                  {"collected", captured_},
                  {std::string(metric::kBallsCleared.name), cleared_},
                  {"route_m", route_},
                  {std::string(metric::kMissionTime.name), t},
                  {"t_limit_s", t_limit},
                  {"success", balls_ == 0 || t < t_limit},
                  {"mean_speed", mean_speed},
                  {std::string(metric::kSpeedRate.name), speed_rate},
                  {"driven_m", driven_},
                  {"last_cleared_s", last_cleared_.toSeconds()}};
    return r_;
  }

 private:
  void closeTrip() {
    Eigen::Vector2d at{0.0, 0.0};
    for (const Eigen::Vector2d& b : trip_) {
      route_ += (b - at).norm();
      at = b;
    }
    route_ += at.norm();
    trip_.clear();
  }

  MissionCheckDef def_;
  CheckResult r_;
  bool started_ = false, serving_ = false, done_ = false;
  int balls_ = 0, captured_ = 0, cleared_ = 0;
  std::vector<Eigen::Vector2d> trip_;
  std::vector<plant::BallId> collected_ids_;
  double route_ = 0.0, driven_ = 0.0;
  Eigen::Vector2d last_pos_{0.0, 0.0};
  SimTime last_t_, moving_time_, last_cleared_;
};

}  // namespace

void MissionCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(collected >= -1 && cleared >= -1, "collected", "must be >= 0, or -1 for all");
  v.check(v0 > 0.0, "v0", "must be > 0", v0);
  v.check(min_speed_rate >= 0.0, "min_speed_rate", "must be >= 0", min_speed_rate);
}

std::unique_ptr<Check> makeCheck(const MissionCheckDef& def, const CheckContext&) {
  return std::make_unique<MissionCheck>(def);
}

}  // namespace hil::bench
