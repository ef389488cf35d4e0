// Reads the plant's BallRefused events and the balls aboard against the storage's truth at the
// same stop; the evidence gives where, and how full the storage was.
#include "bench/checks/storage_check.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include "common/error.hpp"

namespace hil::bench {
namespace {

// The balls the storage holds: the ramp, the turntable and the track. A ball in the serve channel
// has left it (it waits for the friction wheel), so a track refilled meanwhile is not overfilled.
int stored(const plant::StorageTruth& s) { return s.in_collector + s.in_turntable + s.in_track; }

class StorageCheck final : public Check {
 public:
  explicit StorageCheck(const StorageCheckDef& def) : def_(def) {
    r_.name = StorageCheckDef::kName;
    r_.budget = "at most " + std::to_string(def.max_refused) + " balls met by the running brush while the storage was full; at most " +
                std::to_string(def.max_overfill) + " balls aboard beyond the track's capacity";
  }

  void observe(const Observation& o) override {
    const plant::StorageTruth& s = o.truth.storage;
    const bool full = s.in_track >= s.track_capacity;
    if (full && !track_full_) {
      ++fills_;
      full_since_ = o.t;
    }
    track_full_ = full;
    for (const plant::PlantEvent& e : o.events) {
      if (e.kind == plant::EventKind::BallRefused) refused(e, s);
      if (e.kind == plant::EventKind::BallCaptured) last_taken_ = e;
    }
    stored_max_ = std::max(stored_max_, stored(s));
    const bool overfull = stored(s) > s.track_capacity + def_.max_overfill;
    if (overfull && !overfull_) overfilled(o.t, s);
    overfull_ = overfull;
  }

  CheckResult finish(SimTime, bool) override {
    r_.summary = std::to_string(refused_) + " balls refused by a full storage; at most " + std::to_string(stored_max_) +
                 " stored (ramp, turntable, track); the track was full " + std::to_string(fills_) + " times" +
                 (fills_ > 0 ? "" : " (a firmware's handling of a full track is not exercised by this run)");
    r_.metrics["refused"] = refused_;
    r_.metrics["stored_max"] = stored_max_;
    r_.metrics["overfills"] = overfills_;
    r_.metrics["track_fills"] = fills_;
    return r_;
  }

 private:
  void refused(const plant::PlantEvent& e, const plant::StorageTruth& s) {
    if (++refused_ <= def_.max_refused) return;
    char b[200];
    std::snprintf(b, sizeof b, "the brush met ball %u at (%.2f, %.2f) with the storage full (%d of %d in the track, %d on the way)",
                  static_cast<unsigned>(e.ball), e.where.x(), e.where.y(), s.in_track, s.track_capacity, s.in_collector + s.in_turntable);
    fail(r_, e.time, b);
  }

  // Once per episode: the stop at which the robot first holds too many, and the ball that did it.
  void overfilled(SimTime t, const plant::StorageTruth& s) {
    ++overfills_;
    char b[160];
    std::snprintf(b, sizeof b, "%d balls aboard, %d more than the track holds (%d in the track, %d on the turntable, %d on the ramp)",
                  stored(s), stored(s) - s.track_capacity, s.in_track, s.in_turntable, s.in_collector);
    std::string what = b;
    if (last_taken_) {
      std::snprintf(b, sizeof b, "; the brush took ball %u at (%.2f, %.2f)", static_cast<unsigned>(last_taken_->ball),
                    last_taken_->where.x(), last_taken_->where.y());
      what += b;
    }
    if (track_full_) {
      std::snprintf(b, sizeof b, ", %.2f s after the track filled", (t - full_since_).toSeconds());
      what += b;
    }
    fail(r_, t, what);
  }

  StorageCheckDef def_;
  CheckResult r_;
  int refused_ = 0, fills_ = 0, overfills_ = 0, stored_max_ = 0;  // fills_: times the track became full
  bool track_full_ = false, overfull_ = false;
  SimTime full_since_;                           // the stop at which the track was last seen becoming full
  std::optional<plant::PlantEvent> last_taken_;  // the latest BallCaptured
};

}  // namespace

void StorageCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_refused >= 0, "max_refused", "must be >= 0", max_refused);
  v.check(max_overfill >= 0, "max_overfill", "must be >= 0", max_overfill);
}

std::unique_ptr<Check> makeCheck(const StorageCheckDef& def, const CheckContext&) {
  return std::make_unique<StorageCheck>(def);
}

}  // namespace hil::bench
