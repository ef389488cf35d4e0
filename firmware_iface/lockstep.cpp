#include "firmware_iface/lockstep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/error.hpp"
#include "firmware_iface/posix_io.hpp"

namespace hil::fwif {

LockstepBench::LockstepBench(Transport& link, const Catalogue& catalogue, LockstepOptions options)
    : link_(link), catalogue_(catalogue), options_(options) {
  const Signal* sync = catalogue.signalOf(Group::Sync, 0);
  const Signal* done = catalogue.signalOf(Group::StepDone, 0);
  if (sync == nullptr || done == nullptr || catalogue.signalOf(Group::StepDone, 1) == nullptr)
    throw ConfigError("signals.sync", "lockstep needs sync.time_us, step_done.time_us and step_done.next_wakeup_us bound");
  // The time wraps at the narrower of the two fields (robot.dbc: 40 bits, 12.7 days).
  const int bits = std::min(sync->length, done->length);
  time_mask_ = bits >= 64 ? ~0ULL : (std::uint64_t{1} << bits) - 1;
}

static StepOutcome::Status statusOf(IoStatus s) {
  switch (s) {
    case IoStatus::Timeout: return StepOutcome::Status::Timeout;
    case IoStatus::Closed: return StepOutcome::Status::Closed;
    default: return StepOutcome::Status::Error;
  }
}

StepOutcome LockstepBench::step(SimTime t, std::span<const CanFrame> inputs) {
  if (const StepOutcome::Status s = begin(t, inputs); s != StepOutcome::Status::Done) return {s, {}, SimTime::max()};
  return finish();
}

StepOutcome::Status LockstepBench::begin(SimTime t, std::span<const CanFrame> inputs) {
  if (t < pending_)  // reached_ is always an earlier pending_
    throw std::invalid_argument("LockstepBench: stop at " + t.str() + " is before the last one");
  batch_.assign(inputs.begin(), inputs.end());
  CanFrame sync;
  catalogue_.encode(Group::Sync, {static_cast<double>(static_cast<std::uint64_t>(t.count()) & time_mask_)}, sync);
  batch_.push_back(sync);
  pending_ = t;
  ++exchanges_;
  const IoStatus s = link_.sendAll(batch_);
  begun_ = s == IoStatus::Ok;
  return begun_ ? StepOutcome::Status::Done : statusOf(s);
}

StepOutcome LockstepBench::finish() {
  StepOutcome out;
  if (!begun_) throw std::invalid_argument("LockstepBench::finish without begin");
  begun_ = false;
  const SimTime t = pending_;
  const bool first = exchanges_ == 1;
  const bool retry = first && options_.first_sync_retry.count() > 0;
  const auto timeout = first && options_.first_step_timeout.count() > 0 ? options_.first_step_timeout : options_.step_timeout;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = posix::timeLeft(deadline);
    if (left.count() <= 0) {
      out.status = StepOutcome::Status::Timeout;
      return out;
    }
    const auto wait = retry ? std::min<std::chrono::microseconds>(left, options_.first_sync_retry) : left;
    const Received r = link_.receive(wait);
    if (r.status == IoStatus::Timeout && retry && posix::timeLeft(deadline).count() > 0) {
      if (const IoStatus s = link_.sendAll(batch_); s != IoStatus::Ok) {
        out.status = statusOf(s);
        return out;
      }
      continue;
    }
    if (r.status != IoStatus::Ok) {
      out.status = statusOf(r.status);
      return out;
    }
    Group g{};
    GroupValues v{};
    if (catalogue_.decode(r.frame, g, v) == DecodeStatus::Ok && g == Group::StepDone) {
      const auto echoed = static_cast<std::uint64_t>(std::llround(v[0]));
      if (echoed != (static_cast<std::uint64_t>(t.count()) & time_mask_)) {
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
