#pragma once
// Lockstep, firmware side: recognise SYNC(t) and answer STEP_DONE(t, next wake-up). With these
// two the firmware's main loop is: on SYNC set the clock to t, handle inputs, run what is due,
// send outputs, send STEP_DONE. Layout from robot.dbc: SYNC 0x010 (5 bytes, TimeUs 0|40),
// STEP_DONE 0x012 (8 bytes, TimeUs 0|40, NextWakeupUs 40|24).

#include <cstdint>

#include "firmware/core/frame.hpp"

namespace fw {

inline constexpr std::uint32_t kSyncId = 0x010;
inline constexpr std::uint32_t kStepDoneId = 0x012;
inline constexpr std::uint32_t kNoWakeup = 0xFFFFFF;  // nothing to do until new input

// True and the 40-bit time when `f` is a SYNC.
bool parseSync(const Frame& f, std::uint64_t& time_us);
// STEP_DONE for the SYNC at time_us, asking to run again after next_wakeup_delay_us (saturating
// at kNoWakeup − 1, 16.7 s); pass kNoWakeup to wait for input instead.
Frame makeStepDone(std::uint64_t time_us, std::uint64_t next_wakeup_delay_us);
inline Frame makeStepDoneWaitingForInput(std::uint64_t time_us) {
  Frame f = makeStepDone(time_us, 0);
  writeLe(f, 40, 24, kNoWakeup);
  return f;
}

}  // namespace fw
