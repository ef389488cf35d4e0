#include "bench/closed_loop.hpp"

#include <chrono>

#include "bench/sensor_frames.hpp"
#include "firmware/targets/link/linked_firmware.hpp"

namespace hil::bench {
namespace {

std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

ClosedLoop::ClosedLoop(const ClosedLoopDef& def, const fwif::Catalogue& catalogue, fwif::Transport& link,
                       fwlink::LinkedFirmware* in_process, fwif::FrameLog* log)
    : catalogue_(catalogue),
      plant_(def.plant, def.seed),
      sensors_(def.sensors, def.plant, def.seed),
      lockstep_(link, catalogue, def.lockstep),
      faults_(def.faults, def.seed),
      in_process_(in_process),
      log_(log),
      step_(def.step) {
  for (std::size_t i = 0; i < def.faults.size(); ++i) def.faults[i].validate("faults[" + std::to_string(i) + "]");
  catalogue.encode(fwif::Group::BenchControl, {3.0, 0.0}, reset_frame_);  // Command 3 = Reset
}

LoopEnd ClosedLoop::runUntil(SimTime end) {
  bool stopped = false;
  while (plant_.now() < end)
    if (const LoopEnd e = next(end, stopped); e != LoopEnd::Reached) return e;
  return LoopEnd::Reached;
}

LoopEnd ClosedLoop::next(SimTime end, bool& stopped) {
  stopped = false;
  while (plant_.now() < end) {
    const SimTime t = plant_.now();
    // At most one stop per plant time: a firmware asking to wake "now" again cannot spin the bench.
    if ((t >= wakeup_ || !inputs_.empty()) && t != exchanged_at_) {
      exchanged_at_ = t;
      stopped = true;  // lastStop() holds what was exchanged, also when the firmware failed
      return exchange(t);
    }
    stepPlant();
  }
  return LoopEnd::Reached;
}

void ClosedLoop::stepPlant() {
  plant_.step(plant_.now(), step_);
  events_.insert(events_.end(), plant_.events().begin(), plant_.events().end());
  faults_.advance(plant_.now(), plant_.truth(), plant_.events());
  samples_.clear();
  faults_.sensors(sensors_.update(plant_.truth()), plant_.now(), samples_);
  for (const sensors::SensorSample& s : samples_) appendFrames(s, catalogue_, inputs_);
}

LoopEnd ClosedLoop::exchange(SimTime t) {
  faults_.toFirmware(inputs_, t, reset_frame_);
  if (log_ != nullptr)
    for (const fwif::CanFrame& f : inputs_) log_->write(t, wallNs(), fwif::Direction::ToFirmware, f);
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
  faults_.fromFirmware(stop_.from_firmware, t);
  // Logged before the verdict: the last frames of a firmware that hangs or dies are its evidence.
  if (log_ != nullptr)
    for (const fwif::CanFrame& f : stop_.from_firmware) log_->write(t, wallNs(), fwif::Direction::FromFirmware, f);
  decodeFirmwareFrames(stop_.from_firmware, catalogue_, stop_.decoded, stop_.undecodable, view_);
  stop_.events = std::span<const plant::PlantEvent>(events_).subspan(events_reported_);
  events_reported_ = events_.size();
  switch (out.status) {
    case fwif::StepOutcome::Status::Done: break;
    case fwif::StepOutcome::Status::Timeout: return LoopEnd::FirmwareHang;
    case fwif::StepOutcome::Status::Closed: return LoopEnd::FirmwareGone;
    case fwif::StepOutcome::Status::Error: return LoopEnd::LinkError;
  }
  applyFirmwareCommands(stop_.decoded, t, plant_, view_, faults_);
  wakeup_ = out.next_wakeup;
  return LoopEnd::Reached;
}

}  // namespace hil::bench
