#include "firmware_iface/lockstep.hpp"

#include <cassert>
#include <cmath>

namespace hil::fwif {

LockstepBench::LockstepBench(Transport& link, const Catalogue& catalogue, LockstepOptions options)
    : link_(link), catalogue_(catalogue), options_(options) {}

static StepOutcome::Status statusOf(IoStatus s) {
  switch (s) {
    case IoStatus::Timeout: return StepOutcome::Status::Timeout;
    case IoStatus::Closed: return StepOutcome::Status::Closed;
    default: return StepOutcome::Status::Error;
  }
}

StepOutcome LockstepBench::step(SimTime t, std::span<const CanFrame> inputs) {
  assert(t >= reached_);
  StepOutcome out;
  batch_.assign(inputs.begin(), inputs.end());
  CanFrame sync;
  catalogue_.encode(Group::Sync, {static_cast<double>(static_cast<std::uint64_t>(t.count()) & kLockstepTimeMask)}, sync);
  batch_.push_back(sync);
  if (const IoStatus s = link_.sendAll(batch_); s != IoStatus::Ok) {
    out.status = statusOf(s);
    return out;
  }
  ++exchanges_;
  const auto deadline = std::chrono::steady_clock::now() + options_.step_timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      out.status = StepOutcome::Status::Timeout;
      return out;
    }
    const Received r = link_.receive(left);
    if (r.status != IoStatus::Ok) {
      out.status = statusOf(r.status);
      return out;
    }
    Group g{};
    GroupValues v{};
    if (catalogue_.decode(r.frame, g, v) == DecodeStatus::Ok && g == Group::StepDone) {
      const auto echoed = static_cast<std::uint64_t>(std::llround(v[0]));
      if (echoed != (static_cast<std::uint64_t>(t.count()) & kLockstepTimeMask)) {
        ++stale_;  // an answer to an earlier SYNC, after a timeout
        continue;
      }
      const auto wake = static_cast<std::uint32_t>(std::llround(v[1]));
      out.next_wakeup = wake == kNoWakeup ? SimTime::max() : t + SimTime::us(wake);
      reached_ = t;
      return out;
    }
    out.from_firmware.push_back(r.frame);
  }
}

}  // namespace hil::fwif
