#pragma once
// Lockstep, firmware side: recognise SYNC(t) and answer STEP_DONE(t, next wake-up). With these
// two the firmware's main loop is: on SYNC set the clock to t, handle inputs, run what is due,
// send outputs, send STEP_DONE. The layouts are robot.dbc's (msg::Sync, msg::StepDone, generated).

#include <cstdint>

#include "firmware/core/frame.hpp"
#include "firmware/core/robot_messages.hpp"

namespace fw {

inline constexpr std::uint32_t kNoWakeup = 0xFFFFFF;  // NextWakeupUs: nothing to do until new input

// True and the 40-bit time when `f` is a SYNC.
bool parseSync(const Frame& f, std::uint64_t& time_us);
// STEP_DONE for the SYNC at time_us, asking to run again after next_wakeup_delay_us (saturating
// at kNoWakeup − 1, 16.7 s); pass kNoWakeup to wait for input instead.
Frame makeStepDone(std::uint64_t time_us, std::uint64_t next_wakeup_delay_us);
inline Frame makeStepDoneWaitingForInput(std::uint64_t time_us) {
  return msg::pack(msg::StepDone{.time_us = time_us, .next_wakeup_us = kNoWakeup});
}

}  // namespace fw
