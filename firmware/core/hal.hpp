#pragma once
// What a target supplies to the firmware core: frames in and out, its own clock and a cycle
// counter for loop timing (DWT_CYCCNT on the STM32F4, a monotonic clock on the host). In
// lockstep the bench's SYNC time is the firmware's time and micros() is not used.

#include <cstdint>

#include "firmware/core/frame.hpp"

namespace fw {

class Hal {
 public:
  virtual std::uint64_t micros() = 0;             // µs since start, monotonic (free-running)
  virtual bool receive(Frame& out) = 0;           // one received frame if there is one; never blocks
  virtual bool transmit(const Frame& f) = 0;      // false when the frame could not be queued
  virtual std::uint32_t cycles() = 0;             // free-running counter, wraps at 32 bits
  virtual std::uint32_t cyclesPerMicrosecond() = 0;

 protected:
  ~Hal() = default;
};

}  // namespace fw
