#pragma once
// Faults at a frame boundary of the link — frames to the firmware (before SYNC) or from it
// (after STEP_DONE): drop, duplicate, delay, reorder, corrupt, bus off; on the way to the
// firmware also a firmware reset, which adds BENCH_CONTROL Reset once per window. Frames held
// back come out, in order, when due (to the firmware: at the first plant step due, published
// then; from it: at the first stop due), ahead of that step's or stop's own frames.

#include <deque>
#include <vector>

#include "fault_injection/boundaries.hpp"
#include "fault_injection/fault_schedule.hpp"

namespace hil::faults {

class FrameFaults final : public FrameInterceptor {
 public:
  // `direction`: Target::ToFirmware or Target::FromFirmware. `reset`: the BENCH_CONTROL Reset
  // frame, encoded by the bench's catalogue (used on the way to the firmware only).
  FrameFaults(FaultSchedule& schedule, Target direction, fwif::CanFrame reset = {});
  void frames(SimTime t, std::vector<fwif::CanFrame>& frames) override;

 private:
  void releaseHeld(SimTime t, std::vector<fwif::CanFrame>& frames);
  void apply(ActiveFault& f, SimTime t, std::vector<fwif::CanFrame>& frames);

  FaultSchedule& schedule_;
  Target direction_;
  fwif::CanFrame reset_;
  struct Held {
    SimTime due;
    fwif::CanFrame frame;
  };
  std::deque<Held> held_;  // delayed frames, in the order they were sent
};

}  // namespace hil::faults
