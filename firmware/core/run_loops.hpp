#pragma once
// The two ways a target drives the firmware.
// Lockstep: the bench owns time. Frames that arrive before SYNC(t) are held and handled as
// arrived at t when it comes; then the cycles due by t run and STEP_DONE(t, next cycle) goes
// out. SYNC's 40-bit time is unwrapped to 64 bits.
// Free-running: the target's own clock; frames are handled as they come, cycles run when due.

#include <cstdint>

#include "firmware/core/firmware.hpp"
#include "firmware/core/hal.hpp"

namespace fw {

class LockstepLoop {
 public:
  explicit LockstepLoop(Hal& hal) : hal_(hal) {}
  // Handles every frame the HAL holds; returns how many SYNCs it answered.
  int poll(Firmware& firmware);
  std::uint64_t now() const { return now_us_; }
  std::uint32_t overflows() const { return overflows_; }  // inputs handled early: the hold was full

 private:
  static constexpr int kHold = 256;  // frames between two SYNCs: ~10 ms of a busy bus
  Hal& hal_;
  Frame held_[kHold];
  int held_n_ = 0;
  std::uint64_t now_us_ = 0;
  std::uint32_t overflows_ = 0;
};

class FreeRunLoop {
 public:
  explicit FreeRunLoop(Hal& hal) : hal_(hal) {}
  // Handles what has arrived and runs what is due; returns µs until the next cycle.
  std::uint32_t poll(Firmware& firmware);

 private:
  Hal& hal_;
};

}  // namespace fw
