#include "firmware_iface/lockstep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/error.hpp"
#include "firmware_iface/bench_groups_views.hpp"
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
  // A mark wider than the time would not wrap with it: latched delivery needs both the same width.
  const Signal* mark = catalogue.signalOf(Group::TimeMark, 0);
  marks_bound_ = mark != nullptr && mark->length >= bits && catalogue.signalOf(Group::LockstepMode, 0) != nullptr;
  if (options_.delivery == Delivery::Latched && !marks_bound_)
    throw ConfigError("lockstep.delivery",
                      "latched needs time_mark.time_us (as wide as sync.time_us) and lockstep_mode.delivery bound");
}

std::span<const std::string_view> deliveryNames() {
  static constexpr std::string_view kNames[] = {"declared", "exact", "latched"};
  return kNames;
}

bool LockstepBench::timeMark(SimTime t, CanFrame& out) const {
  return catalogue_.encode(Group::TimeMark, {static_cast<double>(static_cast<std::uint64_t>(t.count()) & time_mask_)}, out);
}

bool LockstepBench::latched() const {
  switch (options_.delivery) {
    case Delivery::Exact: return false;
    case Delivery::Latched: return true;
    case Delivery::Declared: return marks_bound_ && declared_ == Delivery::Latched;
  }
  return false;
}

void LockstepBench::forgetDeclarationOnReset(std::span<const TimedFrame> inputs) {
  // A firmware told to reset restarts as a new one: exact until it declares again.
  const Message* control = catalogue_.messageOf(Group::BenchControl);
  if (control == nullptr || !declared_) return;
  for (const TimedFrame& in : inputs) {
    if (in.frame.id != control->id || in.frame.extended != control->extended) continue;
    Group g{};
    GroupValues v{};
    if (catalogue_.decode(in.frame, g, v) == DecodeStatus::Ok && g == Group::BenchControl &&
        views::BenchControl::from(v).command == views::BenchControl::Command::Reset)
      declared_.reset();
  }
}

void LockstepBench::noteDeclaration(const GroupValues& v) {
  if (!marks_bound_) return;
  const auto d = views::LockstepMode::from(v).delivery;
  declared_ = d == views::LockstepMode::Delivery::Latched ? Delivery::Latched : Delivery::Exact;
}

static StepOutcome::Status statusOf(IoStatus s) {
  switch (s) {
    case IoStatus::Timeout: return StepOutcome::Status::Timeout;
    case IoStatus::Closed: return StepOutcome::Status::Closed;
    default: return StepOutcome::Status::Error;
  }
}

StepOutcome LockstepBench::step(SimTime t, std::span<const CanFrame> inputs) {
  untimed_.clear();
  for (const CanFrame& f : inputs) untimed_.push_back({t, f});
  if (const StepOutcome::Status s = begin(t, untimed_); s != StepOutcome::Status::Done) return {s, {}, SimTime::max()};
  return finish();
}

StepOutcome::Status LockstepBench::begin(SimTime t, std::span<const TimedFrame> inputs) {
  if (t < pending_)  // reached_ is always an earlier pending_
    throw std::invalid_argument("LockstepBench: stop at " + t.str() + " is before the last one");
  batch_.clear();
  const bool mark = latched();
  // Latched: the frames published at the stop's own time go first and unmarked, as exact delivery
  // sends them (an unmarked frame is taken at the SYNC that follows); each earlier group follows
  // after its TIME_MARK. In paper_16_balls.yaml half the marks go so: the encoders'.
  if (mark)
    for (const TimedFrame& in : inputs)
      if (in.at == t) batch_.push_back(in.frame);
  SimTime group = SimTime::min();
  for (const TimedFrame& in : inputs) {
    if (in.at > t) throw std::invalid_argument("LockstepBench: an input published at " + in.at.str() + " sent at " + t.str());
    if (mark && in.at == t) continue;
    if (mark && in.at != group) {
      group = in.at;
      CanFrame m;
      timeMark(in.at, m);
      batch_.push_back(m);
      ++marks_;
    }
    batch_.push_back(in.frame);
  }
  CanFrame sync;
  catalogue_.encode(Group::Sync, {static_cast<double>(static_cast<std::uint64_t>(t.count()) & time_mask_)}, sync);
  batch_.push_back(sync);
  pending_ = t;
  ++exchanges_;
  const IoStatus s = link_.sendAll(batch_);
  begun_ = s == IoStatus::Ok;
  if (begun_) forgetDeclarationOnReset(inputs);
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
    const bool decoded = catalogue_.decode(r.frame, g, v) == DecodeStatus::Ok;
    if (decoded && g == Group::StepDone) {
      const auto echoed = static_cast<std::uint64_t>(std::llround(v[0]));
      if (echoed != (static_cast<std::uint64_t>(t.count()) & time_mask_)) {
        ++stale_;  // an answer to an earlier SYNC, after a timeout (or a firmware that answers the wrong time)
        last_stale_us_ = echoed;
        continue;
      }
      const auto wake = static_cast<std::uint32_t>(std::llround(v[1]));
      out.next_wakeup = wake == kNoWakeup ? SimTime::max() : t + SimTime::us(wake);
      reached_ = t;
      return out;
    }
    if (decoded && g == Group::LockstepMode) noteDeclaration(v);
    out.from_firmware.push_back(r.frame);
  }
}

}  // namespace hil::fwif
