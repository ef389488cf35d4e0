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
  for (std::size_t i = 0; i < o.received.size(); ++i)  // real time: each at its arrival
    log_.write(i < o.arrived.size() ? o.arrived[i] : o.t, wall, fwif::Direction::FromFirmware, o.received[i]);
}

}  // namespace hil::bench
