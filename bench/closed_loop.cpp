#include "bench/closed_loop.hpp"

#include "bench/sensor_frames.hpp"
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

}  // namespace

ClosedLoop::ClosedLoop(const ClosedLoopDef& def, const fwif::Catalogue& catalogue, fwif::Transport& link,
                       fwlink::LinkedFirmware* in_process)
    : catalogue_(catalogue),
      plant_(def.plant, def.seed),
      sensors_(def.sensors, def.plant, def.seed),
      lockstep_(link, catalogue, def.lockstep),
      faults_(validated(def.faults), def.seed, resetFrame(catalogue)),
      in_process_(in_process),
      control_(catalogue.messageOf(fwif::Group::BenchControl)),
      step_(def.step) {
  faults_.attach(boundaries_);
}

LoopEnd ClosedLoop::runUntil(SimTime end) {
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

bool ClosedLoop::stopDue(SimTime t) const {
  if (t >= wakeup_) return true;
  // Latched inputs wait for the wake-up; a firmware that asked for none still gets them when due,
  // and a command (a reset reboots it) goes at once.
  return !inputs_.empty() && (!lockstep_.latched() || wakeup_ == SimTime::max() || command_due_);
}

bool ClosedLoop::notifyTaps() {
  const Observation o{stop_.t,           plant_.truth(),       stop_.events, stop_.decoded, stop_.to_firmware,
                      stop_.undecodable, stop_.from_firmware, state_,       wakeup_,       stop_.latched};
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
  boundaries_.fromFirmware(t, stop_.from_firmware);
  decodeFirmwareFrames(stop_.from_firmware, t, catalogue_, stop_.decoded, stop_.undecodable, state_);
  stop_.events = std::span<const plant::PlantEvent>(events_).subspan(events_reported_);
  events_reported_ = events_.size();
  switch (out.status) {
    case fwif::StepOutcome::Status::Done: break;
    case fwif::StepOutcome::Status::Timeout: return LoopEnd::FirmwareHang;
    case fwif::StepOutcome::Status::Closed: return LoopEnd::FirmwareGone;
    case fwif::StepOutcome::Status::Error: return LoopEnd::LinkError;
  }
  applyFirmwareCommands(stop_.decoded, t, plant_, state_, boundaries_);
  wakeup_ = out.next_wakeup;
  return LoopEnd::Reached;
}

}  // namespace hil::bench
