#pragma once
// The firmware's frames → what the plant obeys. Each frame is decoded once, at the stop it
// arrived in; wheel and mechanism commands are applied at that stop's time, every other firmware
// frame is kept as an observation (state, pose, loop timing) for checks and reports. Frames the
// catalogue does not know are counted, never fatal.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/sim_time.hpp"
#include "fault_injection/injector.hpp"
#include "firmware_iface/catalogue.hpp"
#include "plant/plant.hpp"

namespace hil::bench {

struct FirmwareView {  // the latest of each firmware report
  std::optional<fwif::GroupValues> state, pose, loop_timing;
  std::uint64_t wheel_commands = 0, mech_commands = 0, unknown_frames = 0, bad_frames = 0;
};

struct DecodedFrame {
  fwif::Group group;
  fwif::GroupValues values;
  const fwif::CanFrame* frame;  // the frame itself, for evidence
};

// Decodes the firmware's `frames`: the catalogue's into `decoded`, the others (counted in `view`
// as unknown or malformed) into `undecodable`. Both point into `frames`.
void decodeFirmwareFrames(std::span<const fwif::CanFrame> frames, const fwif::Catalogue& catalogue,
                          std::vector<DecodedFrame>& decoded, std::vector<const fwif::CanFrame*>& undecodable,
                          FirmwareView& view);
// Applies the commands among `frames` to `plant` at time t; actuator faults in `faults` change
// them as the plant obeys them.
void applyFirmwareCommands(std::span<const DecodedFrame> frames, SimTime t, plant::Plant& plant, FirmwareView& view,
                           const faults::FaultInjector& faults);

}  // namespace hil::bench
