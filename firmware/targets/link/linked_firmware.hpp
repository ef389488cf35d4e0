#pragma once
// The reference firmware attached to a link: its core, a LinkHal and the lockstep or
// free-running loop, with BENCH_CONTROL Reset honoured by constructing the core afresh (what
// a reset does to a microcontroller's RAM). In the bench's own thread over inproc:// it is the
// bench's default firmware: poll it between LockstepBench::begin() and finish().

#include <cstdint>
#include <memory>

#include "firmware/core/config.hpp"
#include "firmware/core/firmware.hpp"
#include "firmware/core/run_loops.hpp"
#include "firmware/targets/link/link_hal.hpp"

namespace hil::fwlink {

class LinkedFirmware {
 public:
  // `delivery`: what its lockstep loop declares (the reference firmware can take its inputs latched).
  explicit LinkedFirmware(fwif::Transport& link, const fw::RobotConfig& config = {},
                          CycleClock clock = CycleClock::Simulated,
                          fw::LockstepLoop::Delivery delivery = fw::LockstepLoop::Delivery::Latched);

  // Lockstep: handles every frame waiting on the link, answering each SYNC; never blocks.
  int pollLockstep();
  // Free-running: handles what arrived, runs what is due; returns µs until the next cycle.
  std::uint32_t pollFreeRunning();

  LinkHal& hal() { return hal_; }
  const fw::Firmware& firmware() const { return *core_; }
  int resets() const { return resets_; }
  std::int64_t benchClockOffset() const { return free_.benchOffset(); }  // µs, free-running: bench − this clock

 private:
  void resetIfAsked();

  fw::RobotConfig config_;
  LinkHal hal_;
  std::unique_ptr<fw::Firmware> core_;  // ~30 KB: on the heap here, static on a microcontroller
  fw::LockstepLoop lockstep_;
  fw::FreeRunLoop free_;
  int resets_ = 0;
};

}  // namespace hil::fwlink
