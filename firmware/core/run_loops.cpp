#include "firmware/core/run_loops.hpp"

#include "firmware/core/lockstep.hpp"

namespace fw {

int LockstepLoop::poll(Firmware& firmware) {
  int answered = 0;
  Frame f;
  while (hal_.receive(f)) {
    std::uint64_t t40 = 0;
    if (parseSync(f, t40)) {
      if (!answer(firmware, t40)) return answered;
      ++answered;
    } else if (parseTimeMark(f, t40)) {
      mark_us_ = unwrap40(t40, now_us_);
      marked_ = true;
    } else if (marked_) {
      firmware.handle(f, mark_us_);
    } else {
      hold(firmware, f);
    }
  }
  return answered;
}

void LockstepLoop::hold(Firmware& firmware, const Frame& f) {
  if (held_n_ < kHold) {
    held_[held_n_++] = f;
    return;
  }
  ++overflows_;
  firmware.handle(f, now_us_);
}

bool LockstepLoop::answer(Firmware& firmware, std::uint64_t t40) {
  now_us_ = unwrap40(t40, now_us_);
  marked_ = false;
  for (int i = 0; i < held_n_; ++i) firmware.handle(held_[i], now_us_);
  held_n_ = 0;
  const std::uint32_t next = firmware.service(now_us_);
  if (!declared_) declared_ = hal_.transmit(msg::pack(msg::LockstepMode{.delivery = delivery_}));
  return hal_.transmit(makeStepDone(t40, next));
}

std::uint32_t FreeRunLoop::poll(Firmware& firmware) {
  Frame f;
  while (hal_.receive(f)) {
    const std::uint64_t now = hal_.micros();
    std::uint64_t t40 = 0;
    if (parseTimeMark(f, t40)) {  // the bench's time now: its clock's offset from this one
      const std::uint64_t bench = nearest40(t40, static_cast<std::int64_t>(now) + offset_us_);
      offset_us_ = static_cast<std::int64_t>(bench) - static_cast<std::int64_t>(now);
      firmware.setBenchClockOffset(offset_us_);
      continue;
    }
    firmware.handle(f, now);
  }
  return firmware.service(hal_.micros());
}

}  // namespace fw
