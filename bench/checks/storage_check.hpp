#pragma once
// Storage: the firmware stops collecting when its storage is full. The plant reports every ball
// the running brush met while the storage could not take it (BallRefused); a firmware that
// ignores its full-track laser, or plans trips over the capacity, pushes balls around instead of
// serving. Its budgets as a scenario sets them (`checks: {storage: …}`), listed once in describe().

#include <memory>
#include <string>

#include "bench/checks/check.hpp"

namespace hil::bench {

struct StorageCheckDef {
  static constexpr const char* kName = "storage";
  static constexpr const char* kAbout = "no ball met by the running brush while the storage is full";

  bool enabled = true;
  int max_refused = 0;  // balls the running brush met while the storage could not take them, at most

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_refused", max_refused, "balls", "met by the running brush while the storage was full, at most");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const StorageCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
