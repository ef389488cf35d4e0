#include "bench/actuation.hpp"

namespace hil::bench {

void applyFirmwareFrames(std::span<const fwif::CanFrame> frames, const fwif::Catalogue& catalogue, SimTime t,
                         plant::Plant& plant, FirmwareView& view, const faults::FaultInjector& faults) {
  for (const fwif::CanFrame& f : frames) {
    fwif::Group g;
    fwif::GroupValues v;
    const fwif::DecodeStatus s = catalogue.decode(f, g, v);
    if (s == fwif::DecodeStatus::UnknownId) {
      ++view.unknown_frames;
      continue;
    }
    if (s != fwif::DecodeStatus::Ok) {
      ++view.bad_frames;
      continue;
    }
    switch (g) {
      case fwif::Group::WheelCmd:
        plant.commandWheels(faults.wheels({v[0], v[1]}), t);
        ++view.wheel_commands;
        break;
      case fwif::Group::MechCmd:
        plant.commandMechanisms(faults.mechanisms({v[0] != 0.0, v[1] != 0.0, v[2] != 0.0, v[3] != 0.0}));
        ++view.mech_commands;
        break;
      case fwif::Group::FwState: view.state = v; break;
      case fwif::Group::Pose: view.pose = v; break;
      case fwif::Group::LoopTiming: view.loop_timing = v; break;
      default: ++view.unknown_frames; break;  // a bench→firmware group coming back
    }
  }
}

}  // namespace hil::bench
