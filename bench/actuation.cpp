#include "bench/actuation.hpp"

namespace hil::bench {

void decodeFirmwareFrames(std::span<const fwif::CanFrame> frames, const fwif::Catalogue& catalogue,
                          std::vector<DecodedFrame>& decoded, std::vector<const fwif::CanFrame*>& undecodable,
                          FirmwareView& view) {
  decoded.clear();
  undecodable.clear();
  for (const fwif::CanFrame& f : frames) {
    DecodedFrame d{fwif::Group::Sync, {}, &f};
    const fwif::DecodeStatus s = catalogue.decode(f, d.group, d.values);
    if (s == fwif::DecodeStatus::Ok) {
      decoded.push_back(d);
      continue;
    }
    undecodable.push_back(&f);
    ++(s == fwif::DecodeStatus::UnknownId ? view.unknown_frames : view.bad_frames);
  }
}

void applyFirmwareCommands(std::span<const DecodedFrame> frames, SimTime t, plant::Plant& plant, FirmwareView& view,
                           const faults::FaultInjector& faults) {
  for (const DecodedFrame& d : frames) {
    const fwif::GroupValues& v = d.values;
    switch (d.group) {
      case fwif::Group::WheelCmd:
        plant.commandWheels(faults.wheels({v[0], v[1]}), t);
        ++view.wheel_commands;
        break;
      case fwif::Group::MechCmd:
        plant.commandMechanisms(faults.mechanisms({v[0] != 0.0, v[1] != 0.0, v[2] != 0.0, v[3] != 0.0}));
        ++view.mech_commands;
        break;
      case fwif::Group::FwState: view.state = v; break;
      case fwif::Group::PoseEst: view.pose = v; break;
      case fwif::Group::LoopTiming: view.loop_timing = v; break;
      default: ++view.unknown_frames; break;  // a bench→firmware group coming back
    }
  }
}

}  // namespace hil::bench
