#include "firmware/core/lockstep.hpp"

namespace fw {

bool parseSync(const Frame& f, std::uint64_t& time_us) {
  msg::Sync sync;
  if (!msg::parse(f, sync)) return false;
  time_us = sync.time_us;
  return true;
}

bool parseTimeMark(const Frame& f, std::uint64_t& time_us) {
  msg::TimeMark mark;
  if (!msg::parse(f, mark)) return false;
  time_us = mark.time_us;
  return true;
}

std::uint64_t unwrap40(std::uint64_t t40, std::uint64_t ref_us) {
  constexpr std::uint64_t kWrap = 1ULL << 40;
  std::uint64_t t = (ref_us & ~(kWrap - 1)) | (t40 & (kWrap - 1));
  if (t < ref_us) t += kWrap;
  return t;
}

std::uint64_t nearest40(std::uint64_t t40, std::int64_t guess) {
  constexpr std::int64_t kWrap = std::int64_t{1} << 40;
  const std::int64_t g = guess > 0 ? guess : 0;
  std::int64_t t = (g & ~(kWrap - 1)) | static_cast<std::int64_t>(t40 & static_cast<std::uint64_t>(kWrap - 1));
  if (t - g > kWrap / 2 && t >= kWrap) t -= kWrap;
  else if (g - t > kWrap / 2) t += kWrap;
  return static_cast<std::uint64_t>(t);
}

Frame makeStepDone(std::uint64_t time_us, std::uint64_t next_wakeup_delay_us) {
  // A wake-up further away than the field holds asks for the latest it can; the firmware asks
  // again at that stop. Only kNoWakeup itself means "not until new input". The time wraps at
  // the field's 40 bits.
  const auto wakeup = static_cast<std::uint32_t>(next_wakeup_delay_us < kNoWakeup ? next_wakeup_delay_us : kNoWakeup - 1);
  return msg::pack(msg::StepDone{.time_us = time_us, .next_wakeup_us = wakeup});
}

}  // namespace fw
