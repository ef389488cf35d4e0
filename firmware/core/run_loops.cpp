#include "firmware/core/run_loops.hpp"

#include "firmware/core/lockstep.hpp"

namespace fw {

int LockstepLoop::poll(Firmware& firmware) {
  int answered = 0;
  Frame f;
  while (hal_.receive(f)) {
    std::uint64_t t40 = 0;
    if (!parseSync(f, t40)) {
      if (held_n_ < kHold) {
        held_[held_n_++] = f;
      } else {
        ++overflows_;
        firmware.handle(f, now_us_);
      }
      continue;
    }
    constexpr std::uint64_t kWrap = 1ULL << 40;
    std::uint64_t t = (now_us_ & ~(kWrap - 1)) | t40;
    if (t < now_us_) t += kWrap;
    now_us_ = t;
    for (int i = 0; i < held_n_; ++i) firmware.handle(held_[i], now_us_);
    held_n_ = 0;
    const std::uint32_t next = firmware.service(now_us_);
    if (!hal_.transmit(makeStepDone(t40, next))) return answered;
    ++answered;
  }
  return answered;
}

std::uint32_t FreeRunLoop::poll(Firmware& firmware) {
  Frame f;
  while (hal_.receive(f)) firmware.handle(f, hal_.micros());
  return firmware.service(hal_.micros());
}

}  // namespace fw
