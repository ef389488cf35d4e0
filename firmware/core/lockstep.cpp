#include "firmware/core/lockstep.hpp"

namespace fw {

bool parseSync(const Frame& f, std::uint64_t& time_us) {
  if (f.id != kSyncId || f.extended || f.len != 5) return false;
  time_us = readLe(f, 0, 40);
  return true;
}

Frame makeStepDone(std::uint64_t time_us, std::uint64_t next_wakeup_delay_us) {
  Frame f;
  f.id = kStepDoneId;
  f.len = 8;
  writeLe(f, 0, 40, time_us);
  // A wake-up further away than the field holds asks for the latest it can; the firmware asks
  // again at that stop. Only kNoWakeup itself means "not until new input".
  writeLe(f, 40, 24, next_wakeup_delay_us < kNoWakeup ? next_wakeup_delay_us : kNoWakeup - 1);
  return f;
}

}  // namespace fw
