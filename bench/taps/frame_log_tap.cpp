#include "bench/taps/frame_log_tap.hpp"

#include <chrono>

namespace hil::bench {
namespace {

std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

void FrameLogTap::observe(const Observation& o) {
  const std::int64_t wall = wallNs();
  // Inputs at their publish times: a latched run logs them as an exact one does.
  for (const fwif::TimedFrame& f : o.to_firmware) log_.write(f.at, wall, fwif::Direction::ToFirmware, f.frame);
  for (const fwif::CanFrame& f : o.received) log_.write(o.t, wall, fwif::Direction::FromFirmware, f);
}

}  // namespace hil::bench
