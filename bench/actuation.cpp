#include "bench/actuation.hpp"

namespace hil::bench {

void keepReport(const DecodedFrame& d, SimTime t, FirmwareState& state) {
  if (const auto s = d.as<fwif::views::FwState>()) {
    if (!state.state || state.state->state != s->state) state.state_since = t;
    state.state = s;
  } else if (const auto p = d.as<fwif::views::PoseEst>()) {
    state.pose = p;
  } else if (const auto l = d.as<fwif::views::LoopTiming>()) {
    state.loop_timing = l;
  }
}

void decodeFirmwareFrames(std::span<const fwif::CanFrame> frames, SimTime t, std::span<const SimTime> arrived,
                          const fwif::Catalogue& catalogue,
                          std::vector<DecodedFrame>& decoded, std::vector<const fwif::CanFrame*>& undecodable,
                          FirmwareState& state) {
  decoded.clear();
  undecodable.clear();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const fwif::CanFrame& f = frames[i];
    DecodedFrame d{fwif::Group::Sync, {}, &f, i < arrived.size() ? arrived[i] : t};
    const fwif::DecodeStatus s = catalogue.decode(f, d.group, d.values);
    if (s == fwif::DecodeStatus::Ok) {
      decoded.push_back(d);
      keepReport(d, d.at, state);
      continue;
    }
    undecodable.push_back(&f);
    ++(s == fwif::DecodeStatus::UnknownId ? state.unknown_frames : state.bad_frames);
  }
}

void applyFirmwareCommands(std::span<const DecodedFrame> frames, SimTime t, plant::Plant& plant, FirmwareState& state,
                           const faults::Boundaries& at) {
  for (const DecodedFrame& d : frames) {
    if (const auto w = d.as<fwif::views::WheelCmd>()) plant.commandWheels(at.wheels({w->left_rpm, w->right_rpm}), t);
    else if (const auto m = d.as<fwif::views::MechCmd>()) plant.commandMechanisms(at.mechanisms({m->brush, m->turntable, m->feed, m->serve_wheel}));
  }
  countCommands(frames, state);
}

void countCommands(std::span<const DecodedFrame> frames, FirmwareState& state) {
  for (const DecodedFrame& d : frames) {
    if (d.group == fwif::Group::WheelCmd) ++state.wheel_commands;
    else if (d.group == fwif::Group::MechCmd) ++state.mech_commands;
    else if (fwif::info(d.group).direction != fwif::Direction::FromFirmware || d.group == fwif::Group::StepDone)
      ++state.unknown_frames;  // not a firmware report either: a bench→firmware group coming back, a stale STEP_DONE
  }
}

}  // namespace hil::bench
