#include "bench/closed_loop.hpp"

#include "bench/sensor_frames.hpp"
#include "common/error.hpp"
#include "firmware/targets/link/linked_firmware.hpp"

namespace hil::bench {
namespace {

// BENCH_CONTROL Reset, what a firmware-reset fault sends.
fwif::CanFrame resetFrame(const fwif::Catalogue& catalogue) {
  fwif::views::BenchControl reset;
  reset.command = fwif::views::BenchControl::Command::Reset;
  fwif::CanFrame f;
  catalogue.encode(reset.kGroup, reset.values(), f);
  return f;
}

// A loop built in code (not from a scenario, which validates its faults) checks them here.
const std::vector<faults::FaultDef>& validated(const std::vector<faults::FaultDef>& defs) {
  faults::validate(defs);
  return defs;
}

constexpr std::string_view kTimingNames[] = {"lockstep", "realtime"};

}  // namespace

std::span<const std::string_view> timingNames() { return kTimingNames; }

ClosedLoop::ClosedLoop(const ClosedLoopDef& def, const fwif::Catalogue& catalogue, fwif::Transport& link,
                       fwlink::LinkedFirmware* in_process)
    : catalogue_(catalogue),
      plant_(def.plant, def.seed),
      sensors_(def.sensors, def.plant, def.seed),
      link_(link),
      lockstep_(link, catalogue, def.lockstep),
      faults_(validated(def.faults), def.seed, resetFrame(catalogue)),
      in_process_(in_process),
      control_(catalogue.messageOf(fwif::Group::BenchControl)),
      step_(def.step) {
  faults_.attach(boundaries_);
  if (def.timing == Timing::Realtime) {
    if (in_process != nullptr)
      throw ConfigError("timing", "realtime needs a firmware on its own clock (exec:, a board), not the in-process reference");
    pacer_.emplace(def.realtime, def.step);
    time_sync_ = def.realtime.time_sync;
    next_time_mark_ = SimTime::zero();
    if (def.realtime.reset_at_start) start_reset_ = resetFrame(catalogue);
  }
}

LoopEnd ClosedLoop::runUntil(SimTime end) { return pacer_ ? runRealtime(end) : runLockstep(end); }

LoopEnd ClosedLoop::runLockstep(SimTime end) {
  while (plant_.now() < end) {
    const SimTime t = plant_.now();
    // At most one stop per plant time: a firmware asking to wake "now" again cannot spin the bench.
    if (stopDue(t) && t != exchanged_at_) {
      exchanged_at_ = t;
      const LoopEnd e = exchange(t);
      const bool ended = notifyTaps();  // also the stop at which the firmware failed
      if (e != LoopEnd::Reached) return e;
      if (ended) return LoopEnd::Ended;
      continue;
    }
    stepPlant();
  }
  return LoopEnd::Reached;
}

// Every plant time is a stop, at its deadline on the wall clock.
LoopEnd ClosedLoop::runRealtime(SimTime end) {
  pacer_->start(link_, start_reset_ ? &*start_reset_ : nullptr);
  while (plant_.now() < end) {
    const LoopEnd e = realtimeStop(plant_.now());
    const bool ended = notifyTaps();
    if (e != LoopEnd::Reached) return e;
    if (ended) return LoopEnd::Ended;
    stepPlant();
  }
  return LoopEnd::Reached;
}

bool ClosedLoop::stopDue(SimTime t) const {
  if (t >= wakeup_) return true;
  // Latched inputs wait for the wake-up; a firmware that asked for none still gets them when due,
  // and a command (a reset reboots it) goes at once.
  return !inputs_.empty() && (!lockstep_.latched() || wakeup_ == SimTime::max() || command_due_);
}

bool ClosedLoop::notifyTaps() {
  const Observation o{stop_.t,           plant_.truth(),       stop_.events, stop_.decoded, stop_.to_firmware,
                      stop_.undecodable, stop_.from_firmware, state_,       wakeup_,       stop_.latched,
                      pacer_ ? &pacer_->lateness() : nullptr,   stop_.arrived, link_.stats().protocol_errors};
  bool ends = false;
  for (StopTap* tap : taps_) {
    tap->observe(o);
    ends = tap->endsRun() || ends;
  }
  return ends;
}

void ClosedLoop::stepPlant() {
  plant_.step(plant_.now(), step_);
  events_.insert(events_.end(), plant_.events().begin(), plant_.events().end());
  boundaries_.afterStep(plant_.now(), plant_.truth(), plant_.events());
  const std::span<const sensors::SensorSample> published = sensors_.update(plant_.truth());
  samples_.assign(published.begin(), published.end());
  boundaries_.samples(plant_.now(), samples_);
  // Frames cross the to-firmware boundary when published, so a fault's timing is the same in
  // either delivery; each keeps its publish time.
  step_frames_.clear();
  for (const sensors::SensorSample& s : samples_) appendFrames(s, catalogue_, step_frames_);
  boundaries_.toFirmware(plant_.now(), step_frames_);
  for (const fwif::CanFrame& f : step_frames_) {
    inputs_.push_back({plant_.now(), f});
    command_due_ = command_due_ || (control_ != nullptr && f.id == control_->id && f.extended == control_->extended);
  }
}

LoopEnd ClosedLoop::exchange(SimTime t) {
  stop_.latched = lockstep_.latched();
  command_due_ = false;
  fwif::StepOutcome out;
  out.status = lockstep_.begin(t, inputs_);
  if (out.status == fwif::StepOutcome::Status::Done) {
    if (in_process_ != nullptr) in_process_->pollLockstep();
    out = lockstep_.finish();
  }
  stop_.t = t;
  stop_.to_firmware.swap(inputs_);
  inputs_.clear();
  stop_.from_firmware = std::move(out.from_firmware);
  stop_.arrived.clear();
  boundaries_.fromFirmware(t, stop_.from_firmware);
  takeFirmwareFrames(t, out.status == fwif::StepOutcome::Status::Done);  // a failed stop's commands are not obeyed
  switch (out.status) {
    case fwif::StepOutcome::Status::Done: break;
    case fwif::StepOutcome::Status::Timeout: return LoopEnd::FirmwareHang;
    case fwif::StepOutcome::Status::Closed: return LoopEnd::FirmwareGone;
    case fwif::StepOutcome::Status::Error: return LoopEnd::LinkError;
  }
  wakeup_ = out.next_wakeup;
  return LoopEnd::Reached;
}

// Reads what the firmware sent before t's deadline (each frame through the from-firmware
// interceptors at its own arrival time), then sends t's inputs at the deadline.
LoopEnd ClosedLoop::realtimeStop(SimTime t) {
  arrivals_.clear();
  const fwif::IoStatus read = pacer_->readUntil(t, link_, arrivals_);
  stop_.from_firmware.clear();
  stop_.arrived.clear();
  for (const fwif::TimedFrame& a : arrivals_) {
    one_.assign(1, a.frame);
    boundaries_.fromFirmware(a.at, one_);
    for (const fwif::CanFrame& f : one_) {
      stop_.from_firmware.push_back(f);
      stop_.arrived.push_back(a.at);
    }
  }
  if (t >= next_time_mark_) {  // the bench's clock, first: a board reads the step's timestamps with it
    if (fwif::CanFrame mark; lockstep_.timeMark(t, mark)) inputs_.insert(inputs_.begin(), {t, mark});
    next_time_mark_ = time_sync_ > SimTime::zero() ? t + time_sync_ : SimTime::max();
  }
  sending_.clear();
  for (const fwif::TimedFrame& f : inputs_) sending_.push_back(f.frame);
  const fwif::IoStatus sent = read == fwif::IoStatus::Ok ? pacer_->send(t, link_, sending_) : read;
  stop_.t = t;
  stop_.latched = false;
  stop_.to_firmware.swap(inputs_);
  inputs_.clear();
  command_due_ = false;
  const bool ok = sent == fwif::IoStatus::Ok;
  takeFirmwareFrames(t, ok);
  if (ok) {
    reached_ = t;
    return LoopEnd::Reached;
  }
  if (sent == fwif::IoStatus::Timeout) return LoopEnd::FirmwareHang;
  return sent == fwif::IoStatus::Closed ? LoopEnd::FirmwareGone : LoopEnd::LinkError;
}

void ClosedLoop::takeFirmwareFrames(SimTime t, bool apply) {
  decodeFirmwareFrames(stop_.from_firmware, t, stop_.arrived, catalogue_, stop_.decoded, stop_.undecodable, state_);
  stop_.events = std::span<const plant::PlantEvent>(events_).subspan(events_reported_);
  events_reported_ = events_.size();
  if (apply) applyFirmwareCommands(stop_.decoded, t, plant_, state_, boundaries_);
}

}  // namespace hil::bench
