#pragma once
// The two ways a target drives the firmware.
// Lockstep: the bench owns time. The loop declares its delivery before its first STEP_DONE.
// Exact: frames that arrive before SYNC(t) are held and handled as arrived at t when it comes.
// Latched: the bench stops only at the firmware's wake-ups and sends each group of inputs after
// a TIME_MARK with the group's publish time; they are handled at once, at that time (no hold).
// Then the cycles due by t run and STEP_DONE(t, next cycle) goes out. The firmware core sees
// the same calls in both: handle(frame, its time) in time order, then service(t) at wake-ups —
// which is why latched delivery is exact for it. 40-bit times are unwrapped to 64 bits.
// Free-running: the target's own clock; frames are handled as they come, cycles run when due. A
// TIME_MARK from a real-time bench is its clock's time: the loop keeps the offset (the latest
// mark's, link latency included) so the core can read the bench's timestamps; its own clock
// never jumps.

#include <cstdint>

#include "firmware/core/firmware.hpp"
#include "firmware/core/hal.hpp"

namespace fw {

class LockstepLoop {
 public:
  using Delivery = msg::LockstepMode::Delivery;
  explicit LockstepLoop(Hal& hal, Delivery delivery = Delivery::Latched) : hal_(hal), delivery_(delivery) {}
  // Handles every frame the HAL holds; returns how many SYNCs it answered.
  int poll(Firmware& firmware);
  std::uint64_t now() const { return now_us_; }
  std::uint32_t overflows() const { return overflows_; }  // inputs handled early: the hold was full
  Delivery delivery() const { return delivery_; }
  // The firmware restarted (a reset): it declares its delivery again before its next STEP_DONE.
  void restarted() { declared_ = false; }

 private:
  static constexpr int kHold = 256;  // frames between two SYNCs: ~10 ms of a busy bus
  bool answer(Firmware& firmware, std::uint64_t t40);  // SYNC(t40): false when STEP_DONE could not go out
  void hold(Firmware& firmware, const Frame& f);

  Hal& hal_;
  Delivery delivery_;
  bool declared_ = false;  // LOCKSTEP_MODE went out
  bool marked_ = false;    // a TIME_MARK came since the last SYNC: frames are handled at mark_us_
  std::uint64_t mark_us_ = 0;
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
  std::int64_t benchOffset() const { return offset_us_; }  // µs, bench − this clock (0: no mark yet)
  // A reset core starts without it: the loop hands it the offset it knows.
  void restarted(Firmware& firmware) const { firmware.setBenchClockOffset(offset_us_); }

 private:
  Hal& hal_;
  std::int64_t offset_us_ = 0;
};

}  // namespace fw
