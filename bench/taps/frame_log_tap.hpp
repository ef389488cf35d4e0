#pragma once
// frames.log as a tap: at each stop, the frames delivered to the firmware before SYNC(t), then
// the firmware's frames before STEP_DONE(t) as received (before any decoding, so a frame the
// catalogue does not know is logged too), stamped with simulated time t. The wall-clock log,
// when asked for, gets the time the stop was observed.

#include "bench/tap.hpp"
#include "firmware_iface/frame_log.hpp"

namespace hil::bench {

class FrameLogTap final : public StopTap {
 public:
  explicit FrameLogTap(fwif::FrameLog& log) : log_(log) {}
  void observe(const Observation& o) override;

 private:
  fwif::FrameLog& log_;
};

}  // namespace hil::bench
