#pragma once
// The progress line on a terminal: simulated time against the scenario's duration, balls
// collected and cleared, redrawn at most every 200 ms of wall time (the only wall clock a tap
// reads: it paces the display, never the run).

#include <chrono>
#include <string>

#include "bench/tap.hpp"

namespace hil::bench {

class ProgressTap final : public StopTap {
 public:
  ProgressTap(std::string name, SimTime duration) : name_(std::move(name)), duration_(duration) {}
  ~ProgressTap() override;  // clears the line
  void observe(const Observation& o) override;

 private:
  std::string name_;
  SimTime duration_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace hil::bench
