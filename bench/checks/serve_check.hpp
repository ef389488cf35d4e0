#pragma once
// Serve cycles: where, when and for how long the firmware serves. Its budgets as a scenario sets them (`checks: {serve: …}`), listed once in
// describe(); the check itself is in serve_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct ServeCheckDef {
  static constexpr const char* kName = "serve";
  static constexpr const char* kAbout = "serves where, when and as long as they should be";

  bool enabled = true;
  double clearing_radius = 1.0;          // m: serving starts only this close to the clearing point
  bool require_full = false;             // true: only with a full track (else a trip may end short)
  SimTime max_duration = SimTime::s(20); // one serve, start to stop
  SimTime empty_running = SimTime::s(3); // feed rod running on an empty storage, at most
  SimTime resume_within = SimTime::s(15);// collecting again after a serve while balls remain
  int max_missed = 0;                    // served balls landing outside the clearing bin, at most
  double feed_wheel_fraction = 0.7;      // the feed rod runs only with the serve wheel at least this fraction of its speed
  SimTime stop_within = SimTime::ms(2500);  // the track emptied (the end laser's trigger) → the serve stopped

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("clearing_radius", clearing_radius, "m", "serving starts only this close to the clearing point");
    a.field("require_full", require_full, "", "true: only with a full track");
    a.field("max_duration", max_duration, "", "one serve, start to stop");
    a.field("empty_running", empty_running, "", "feed rod running on an empty storage, at most");
    a.field("resume_within", resume_within, "", "collecting again after a serve while balls remain");
    a.field("max_missed", max_missed, "balls", "served balls landing outside the clearing bin, at most");
    a.field("feed_wheel_fraction", feed_wheel_fraction, "", "the feed rod runs only with the serve wheel at least this fraction of its nominal speed");
    a.field("stop_within", stop_within, "", "the track emptied (what the end laser triggers on) → the serve stopped");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const ServeCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
