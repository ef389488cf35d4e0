#pragma once
// End conditions, as taps: the run ends once the firmware has reported Standby for a while
// (the robot says it is done; the safety check still watches it stand still), or when the
// process was asked to stop (SIGINT/SIGTERM set a flag; the run ends cleanly at the next stop).

#include <csignal>

#include "bench/tap.hpp"

namespace hil::bench {

class StandbyEnd final : public StopTap {
 public:
  explicit StandbyEnd(SimTime after) : after_(after) {}
  void observe(const Observation& o) override;
  bool endsRun() const override { return ended_; }

 private:
  SimTime after_;
  bool ended_ = false;
};

class InterruptEnd final : public StopTap {
 public:
  // `flag`: set non-zero by a signal handler; nullptr: never.
  explicit InterruptEnd(const volatile std::sig_atomic_t* flag) : flag_(flag) {}
  void observe(const Observation&) override { ended_ = ended_ || (flag_ != nullptr && *flag_ != 0); }
  bool endsRun() const override { return ended_; }

 private:
  const volatile std::sig_atomic_t* flag_;
  bool ended_ = false;
};

}  // namespace hil::bench
