#include "firmware/core/lockstep.hpp"

namespace fw {

bool parseSync(const Frame& f, std::uint64_t& time_us) {
  msg::Sync sync;
  if (!msg::parse(f, sync)) return false;
  time_us = sync.time_us;
  return true;
}

Frame makeStepDone(std::uint64_t time_us, std::uint64_t next_wakeup_delay_us) {
  // A wake-up further away than the field holds asks for the latest it can; the firmware asks
  // again at that stop. Only kNoWakeup itself means "not until new input". The time wraps at
  // the field's 40 bits.
  const auto wakeup = static_cast<std::uint32_t>(next_wakeup_delay_us < kNoWakeup ? next_wakeup_delay_us : kNoWakeup - 1);
  return msg::pack(msg::StepDone{.time_us = time_us, .next_wakeup_us = wakeup});
}

}  // namespace fw
