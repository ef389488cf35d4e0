#include "bench/actuation.hpp"

namespace hil::bench {

void keepReport(const DecodedFrame& d, SimTime t, FirmwareState& state) {
  switch (d.group) {
    case fwif::Group::FwState:
      if (!state.state || (*state.state)[0] != d.values[0]) state.state_since = t;
      state.state = d.values;
      break;
    case fwif::Group::PoseEst: state.pose = d.values; break;
    case fwif::Group::LoopTiming: state.loop_timing = d.values; break;
    default: break;
  }
}

void decodeFirmwareFrames(std::span<const fwif::CanFrame> frames, SimTime t, const fwif::Catalogue& catalogue,
                          std::vector<DecodedFrame>& decoded, std::vector<const fwif::CanFrame*>& undecodable,
                          FirmwareState& state) {
  decoded.clear();
  undecodable.clear();
  for (const fwif::CanFrame& f : frames) {
    DecodedFrame d{fwif::Group::Sync, {}, &f};
    const fwif::DecodeStatus s = catalogue.decode(f, d.group, d.values);
    if (s == fwif::DecodeStatus::Ok) {
      decoded.push_back(d);
      keepReport(d, t, state);
      continue;
    }
    undecodable.push_back(&f);
    ++(s == fwif::DecodeStatus::UnknownId ? state.unknown_frames : state.bad_frames);
  }
}

void applyFirmwareCommands(std::span<const DecodedFrame> frames, SimTime t, plant::Plant& plant, FirmwareState& state,
                           const faults::Boundaries& at) {
  for (const DecodedFrame& d : frames) {
    const fwif::GroupValues& v = d.values;
    switch (d.group) {
      case fwif::Group::WheelCmd:
        plant.commandWheels(at.wheels({v[0], v[1]}), t);
        ++state.wheel_commands;
        break;
      case fwif::Group::MechCmd:
        plant.commandMechanisms(at.mechanisms({v[0] != 0.0, v[1] != 0.0, v[2] != 0.0, v[3] != 0.0}));
        ++state.mech_commands;
        break;
      case fwif::Group::FwState: case fwif::Group::PoseEst: case fwif::Group::LoopTiming: break;  // reports: decodeFirmwareFrames
      default: ++state.unknown_frames; break;  // a bench→firmware group coming back
    }
  }
}

}  // namespace hil::bench
