#pragma once
// What a target supplies to the firmware core: frames in and out, its own clock and a cycle
// counter for loop timing (DWT_CYCCNT on the STM32F4, a monotonic clock on the host). In
// lockstep the bench's SYNC time is the firmware's time and micros() is not used.

#include <cstdint>

#include "firmware/core/frame.hpp"

namespace fw {

// The cycle counter alone: what a part of the core that times its own kernel needs.
class CycleCounter {
 public:
  virtual std::uint32_t cycles() = 0;             // cycles run, wraps at 32 bits; may stand still while a lockstep firmware waits
  virtual std::uint32_t cyclesPerMicrosecond() = 0;

 protected:
  ~CycleCounter() = default;
};

class Hal : public CycleCounter {
 public:
  virtual std::uint64_t micros() = 0;             // µs since start, monotonic (free-running)
  virtual bool receive(Frame& out) = 0;           // one received frame if there is one; never blocks
  virtual bool transmit(const Frame& f) = 0;      // false when the frame could not be queued

 protected:
  ~Hal() = default;
};

// What one kernel took, in cycle counts: the last time and at most (KERNEL_TIMING).
struct KernelCost {
  std::uint32_t last = 0, max = 0;
  void add(std::uint32_t counts) {
    last = counts;
    if (counts > max) max = counts;
  }
};

}  // namespace fw
