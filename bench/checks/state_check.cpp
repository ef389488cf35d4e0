// Each FW_STATE is compared with the truth at the stop it arrived in. A count may lag the truth
// (the firmware debounces its lasers, a ball takes a moment from brush to track) but not for
// longer than the debounce budget: a disagreement that outlasts it is a wrong report.
#include "bench/checks/state_check.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "common/error.hpp"

namespace hil::bench {
namespace {

// A disagreement between a reported and a true value, and for how long it has lasted.
class Disagreement {
 public:
  // Returns true once, when the disagreement first outlasts `budget`.
  bool update(bool differs, SimTime t, SimTime budget) {
    if (!differs) {
      since_.reset();
      return false;
    }
    if (!since_) since_ = t;
    longest_ = std::max(longest_, t - *since_);
    if (t - *since_ <= budget || flagged_) return false;
    flagged_ = true;
    return true;
  }
  SimTime longest() const { return longest_; }

 private:
  std::optional<SimTime> since_;
  SimTime longest_;
  bool flagged_ = false;
};

// What BallsStored may truthfully say: at least what the track laser can see, at most what the
// robot really holds (a ball on the ramp or the turntable is known only to a firmware that
// counted it going in).
bool storedPlausible(int stored, const plant::StorageTruth& s) { return stored >= s.in_track && stored <= s.aboard(); }

class StateCheck final : public Check {
 public:
  explicit StateCheck(const StateCheckDef& def) : def_(def) {
    r_.name = StateCheckDef::kName;
    char b[320];
    std::snprintf(b, sizeof b,
                  "BallsStored between the balls in the track and in the robot (outside Serve) within %.1f s; "
                  "BallsRemaining <= balls on the floor + %d within %.1f s; Standby within %.0f s of a clear field",
                  def.stored_debounce.toSeconds(), def.remaining_slack, def.remaining_debounce.toSeconds(), def.standby_within.toSeconds());
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    const int held = o.truth.storage.aboard(), floor = static_cast<int>(o.truth.floor.size());
    const bool clear = held == 0 && floor == 0 && o.truth.flying.empty();
    if (!clear) {
      clear_since_.reset();
      standby_at_.reset();
    } else if (!clear_since_) {
      clear_since_ = o.t;
    }
    if (clear && o.firmware.in(FirmwareState::State::Standby) && !standby_at_) standby_at_ = o.t;
    for (const DecodedFrame& d : o.from_firmware) {
      const auto s = d.as<fwif::views::FwState>();
      if (!s) continue;
      ++reports_;
      char b[160];
      const int stored = static_cast<int>(s->balls_stored), remaining = static_cast<int>(s->balls_remaining);
      // While serving the count is the firmware's plan for the serve, not a measurement: balls
      // leave faster than the end laser can count them, so it is judged outside Serve only.
      const bool serving = s->state == FirmwareState::State::Serve;
      if (stored_.update(!serving && !storedPlausible(stored, o.truth.storage), o.t, def_.stored_debounce)) {
        std::snprintf(b, sizeof b, "BallsStored %d but %d balls in the robot, %d of them in the track, for longer than %.1f s", stored, held,
                      o.truth.storage.in_track, def_.stored_debounce.toSeconds());
        fail(r_, o.t, b, d.frame);
      }
      if (remaining_.update(remaining > floor + def_.remaining_slack, o.t, def_.remaining_debounce)) {
        std::snprintf(b, sizeof b, "BallsRemaining %d but %d balls on the floor, for longer than %.1f s", remaining, floor,
                      def_.remaining_debounce.toSeconds());
        fail(r_, o.t, b, d.frame);
      }
    }
  }

  CheckResult finish(SimTime end, bool) override {
    if (reports_ == 0) fail(r_, end, "no FW_STATE at all");
    std::string standby = judgeStandby(end);
    char b[240];
    std::snprintf(b, sizeof b, "%llu reports; BallsStored off the truth for %.2f s at most, BallsRemaining over it for %.2f s at most; %s",
                  static_cast<unsigned long long>(reports_), stored_.longest().toSeconds(), remaining_.longest().toSeconds(),
                  standby.c_str());
    r_.summary = b;
    r_.metrics["stored_longest_off_s"] = stored_.longest().toSeconds();
    r_.metrics["remaining_longest_over_s"] = remaining_.longest().toSeconds();
    return r_;
  }

 private:
  std::string judgeStandby(SimTime end) {
    char b[160];
    if (!clear_since_) return "Standby not judged: the field was never clear";
    const SimTime clear = *clear_since_;
    if (standby_at_) {
      r_.metrics["standby_after_clear_s"] = (*standby_at_ - clear).toSeconds();
      if (*standby_at_ - clear > def_.standby_within) {
        std::snprintf(b, sizeof b, "Standby %.1f s after the field was clear", (*standby_at_ - clear).toSeconds());
        fail(r_, *standby_at_, b);
      }
      std::snprintf(b, sizeof b, "Standby %.1f s after the field was clear", (*standby_at_ - clear).toSeconds());
      return b;
    }
    if (end - clear > def_.standby_within) {
      std::snprintf(b, sizeof b, "no Standby in the %.1f s after the field was clear at %.3f s", (end - clear).toSeconds(), clear.toSeconds());
      fail(r_, end, b);
      return b;
    }
    std::snprintf(b, sizeof b, "Standby not judged: the run ended %.1f s after the field was clear", (end - clear).toSeconds());
    return b;
  }

  StateCheckDef def_;
  CheckResult r_;
  std::uint64_t reports_ = 0;
  Disagreement stored_, remaining_;
  std::optional<SimTime> clear_since_, standby_at_;
};

}  // namespace

void StateCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(stored_debounce >= SimTime::zero(), "stored_debounce", "must be >= 0");
  v.check(remaining_debounce >= SimTime::zero(), "remaining_debounce", "must be >= 0");
  v.check(remaining_slack >= 0, "remaining_slack", "must be >= 0", remaining_slack);
  v.check(standby_within > SimTime::zero(), "standby_within", "must be > 0");
}

std::unique_ptr<Check> makeCheck(const StateCheckDef& def, const CheckContext&) {
  return std::make_unique<StateCheck>(def);
}

}  // namespace hil::bench
