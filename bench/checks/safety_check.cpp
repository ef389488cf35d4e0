// Safety: collisions of the chassis with walls and obstacles (plant events), and motion after
// the firmware reports Standby (truth speed above the budget once the settle time has passed).
#include <cstdio>

#include "bench/checks/safety_check.hpp"

#include "common/error.hpp"

namespace hil::bench {
namespace {

class SafetyCheck final : public Check {
 public:
  explicit SafetyCheck(const SafetyCheckDef& def) : def_(def) {
    r_.name = "safety";
    char b[200];
    std::snprintf(b, sizeof b, "collisions <= %d; after Standby, speed <= %.3f m/s and turn rate <= %.3f rad/s once %.1f s have passed",
                  def.max_collisions, def.still_speed, def.still_yaw_rate, def.settle.toSeconds());
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    for (const plant::PlantEvent& e : o.events) {
      if (e.kind != plant::EventKind::CollisionBegin) continue;
      ++collisions_;
      if (collisions_ > def_.max_collisions) {
        char b[128];
        std::snprintf(b, sizeof b, "collision with %s %u at %.2f m/s, at (%.2f, %.2f)",
                      e.target.kind == plant::ContactTarget::Kind::Wall ? "wall" : "obstacle", e.target.index, e.speed,
                      e.where.x(), e.where.y());
        fail(r_, e.time, b);
      }
    }
    if (o.firmware.in(FirmwareState::State::Standby)) standby_since_ = o.firmware.state_since;
    else standby_since_.reset();
    if (standby_since_ && o.t - *standby_since_ >= def_.settle) {
      const double v = o.truth.chassis.velocity.norm(), w = std::fabs(o.truth.chassis.yaw_rate);
      watched_ = true;
      if ((v > def_.still_speed || w > def_.still_yaw_rate) && !moving_flagged_) {
        moving_flagged_ = true;
        char b[128];
        std::snprintf(b, sizeof b, "moving at %.3f m/s, turning at %.3f rad/s after Standby since %.3f s", v, w, standby_since_->toSeconds());
        fail(r_, o.t, b);
      }
    }
  }

  CheckResult finish(SimTime, bool) override {
    r_.summary = std::to_string(collisions_) + " collisions";
    if (standby_since_)
      r_.summary += ", stood by from " + formatSeconds(*standby_since_) +
                    (watched_ ? "" : " (stillness not judged: the run ended within the settle time)");
    r_.metrics["collisions"] = collisions_;
    return r_;
  }

 private:
  SafetyCheckDef def_;
  CheckResult r_;
  int collisions_ = 0;
  std::optional<SimTime> standby_since_;
  bool moving_flagged_ = false, watched_ = false;  // watched_: stillness judged at least once
};

}  // namespace

void SafetyCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_collisions >= 0, "max_collisions", "must be >= 0", max_collisions);
  v.check(still_speed >= 0.0, "still_speed", "must be >= 0", still_speed);
  v.check(still_yaw_rate >= 0.0, "still_yaw_rate", "must be >= 0", still_yaw_rate);
  v.check(settle >= SimTime::zero(), "settle", "must be >= 0");
}

std::unique_ptr<Check> makeCheck(const SafetyCheckDef& def, const CheckContext&) {
  return std::make_unique<SafetyCheck>(def);
}

}  // namespace hil::bench
