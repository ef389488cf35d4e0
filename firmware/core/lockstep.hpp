#pragma once
// Lockstep, firmware side: recognise SYNC(t) and answer STEP_DONE(t, next wake-up). With these
// two the firmware's main loop is: on SYNC set the clock to t, handle inputs, run what is due,
// send outputs, send STEP_DONE. A firmware that declares latched delivery (LOCKSTEP_MODE, before
// its first STEP_DONE) also gets TIME_MARKs: each group of inputs follows one with the group's
// publish time. The layouts are robot.dbc's (msg::Sync, msg::TimeMark, msg::StepDone,
// msg::LockstepMode, generated).

#include <cstdint>

#include "firmware/core/frame.hpp"
#include "firmware/core/robot_messages.hpp"

namespace fw {

inline constexpr std::uint32_t kNoWakeup = 0xFFFFFF;  // NextWakeupUs: nothing to do until new input

// True and the 40-bit time when `f` is a SYNC.
bool parseSync(const Frame& f, std::uint64_t& time_us);
// True and the 40-bit publish time when `f` is a TIME_MARK.
bool parseTimeMark(const Frame& f, std::uint64_t& time_us);
// The 64-bit time a 40-bit one stands for: the first not earlier than `ref_us` (the last known time).
std::uint64_t unwrap40(std::uint64_t t40, std::uint64_t ref_us);
// The 64-bit time with these 40 low bits nearest `guess`, behind it or ahead (a free-running
// target reading a real-time bench's TIME_MARK, which may be behind its guess).
std::uint64_t nearest40(std::uint64_t t40, std::int64_t guess);
// STEP_DONE for the SYNC at time_us, asking to run again after next_wakeup_delay_us (saturating
// at kNoWakeup − 1, 16.7 s); pass kNoWakeup to wait for input instead.
Frame makeStepDone(std::uint64_t time_us, std::uint64_t next_wakeup_delay_us);
inline Frame makeStepDoneWaitingForInput(std::uint64_t time_us) {
  return msg::pack(msg::StepDone{.time_us = time_us, .next_wakeup_us = kNoWakeup});
}

}  // namespace fw
