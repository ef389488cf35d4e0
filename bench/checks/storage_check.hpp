#pragma once
// Storage: the firmware stops collecting when its storage is full. Two oracles from the plant's
// truth: every ball the running brush met while the storage could not take it (BallRefused),
// and more balls aboard than the track holds (the rest wait on the turntable or the ramp with no
// room to go to; a ball in the serve channel has left the storage). A firmware that ignores its
// full-track laser, ends trips only by its plan, or counts only the balls its laser sees, takes
// balls it has no room for. Budgets as a scenario sets them (`checks: {storage: …}`), listed
// once in describe().

#include <memory>
#include <string>

#include "bench/checks/check.hpp"

namespace hil::bench {

struct StorageCheckDef {
  static constexpr const char* kName = "storage";
  static constexpr const char* kAbout = "no ball met by the running brush while the storage is full, none aboard beyond the track's room";

  bool enabled = true;
  int max_refused = 0;  // balls the running brush met while the storage could not take them, at most
  int max_overfill = 0;  // balls aboard beyond the track's capacity (on the turntable or the ramp), at most

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_refused", max_refused, "balls", "met by the running brush while the storage was full, at most");
    a.field("max_overfill", max_overfill, "balls", "aboard beyond the track's capacity (on the turntable or the ramp), at most");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const StorageCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
