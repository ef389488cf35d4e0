// Reads the plant's BallRefused events; the evidence gives where, and how full the storage was.
#include "bench/checks/storage_check.hpp"

#include <cstdio>

#include "common/error.hpp"

namespace hil::bench {
namespace {

class StorageCheck final : public Check {
 public:
  explicit StorageCheck(const StorageCheckDef& def) : def_(def) {
    r_.name = StorageCheckDef::kName;
    r_.budget = "at most " + std::to_string(def.max_refused) + " balls met by the running brush while the storage was full";
  }

  void observe(const Observation& o) override {
    const plant::StorageTruth& s = o.truth.storage;
    for (const plant::PlantEvent& e : o.events) {
      if (e.kind != plant::EventKind::BallRefused) continue;
      ++refused_;
      if (refused_ <= def_.max_refused) continue;
      char b[200];
      std::snprintf(b, sizeof b, "the brush met ball %u at (%.2f, %.2f) with the storage full (%d of %d in the track, %d on the way)",
                    static_cast<unsigned>(e.ball), e.where.x(), e.where.y(), s.in_track, s.track_capacity,
                    s.in_collector + s.in_turntable);
      fail(r_, e.time, b);
    }
    if (s.in_track >= s.track_capacity && !track_full_) ++fills_;
    track_full_ = s.in_track >= s.track_capacity;
  }

  CheckResult finish(SimTime, bool) override {
    r_.summary = std::to_string(refused_) + " balls refused by a full storage; the track was full " + std::to_string(fills_) + " times" +
                 (fills_ > 0 ? "" : " (a firmware's handling of a full track is not exercised by this run)");
    r_.metrics["refused"] = refused_;
    r_.metrics["track_fills"] = fills_;
    return r_;
  }

 private:
  StorageCheckDef def_;
  CheckResult r_;
  int refused_ = 0, fills_ = 0;  // fills_: times the track became full
  bool track_full_ = false;
};

}  // namespace

void StorageCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_refused >= 0, "max_refused", "must be >= 0", max_refused);
}

std::unique_ptr<Check> makeCheck(const StorageCheckDef& def, const CheckContext&) {
  return std::make_unique<StorageCheck>(def);
}

}  // namespace hil::bench
