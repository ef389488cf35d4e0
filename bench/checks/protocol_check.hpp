#pragma once
// Protocol: firmware frames the catalogue can decode. Its budgets as a scenario sets them (`checks: {protocol: …}`), listed once in
// describe(); the check itself is in protocol_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct ProtocolCheckDef {
  static constexpr const char* kName = "protocol";
  static constexpr const char* kAbout = "frames the catalogue can decode";
  static constexpr bool kFramesOnly = true;  // judges the frames alone: an offline re-check needs no truth

  bool enabled = true;
  int max_bad_frames = 0;  // firmware frames the catalogue cannot decode (unknown id, wrong length)

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_bad_frames", max_bad_frames, "", "firmware frames the catalogue cannot decode");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const ProtocolCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
