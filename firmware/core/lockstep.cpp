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
  writeLe(f, 40, 24, next_wakeup_delay_us < kNoWakeup ? next_wakeup_delay_us : kNoWakeup);
  return f;
}

}  // namespace fw
