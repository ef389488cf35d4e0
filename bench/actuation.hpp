#pragma once
// The firmware's frames → what the plant obeys. Wheel and mechanism commands are applied at
// the time of the stop they arrived in; every other firmware frame is kept as an observation
// (state, pose, loop timing) for checks and reports. Frames the catalogue does not know are
// counted, never fatal.

#include <cstdint>
#include <optional>
#include <span>

#include "common/sim_time.hpp"
#include "fault_injection/injector.hpp"
#include "firmware_iface/catalogue.hpp"
#include "plant/plant.hpp"

namespace hil::bench {

struct FirmwareView {  // the latest of each firmware report
  std::optional<fwif::GroupValues> state, pose, loop_timing;
  std::uint64_t wheel_commands = 0, mech_commands = 0, unknown_frames = 0, bad_frames = 0;
};

// Decodes `frames` and applies the commands among them to `plant` at time t.
// Actuator faults in `faults` change the commands as the plant obeys them.
void applyFirmwareFrames(std::span<const fwif::CanFrame> frames, const fwif::Catalogue& catalogue, SimTime t,
                         plant::Plant& plant, FirmwareView& view, const faults::FaultInjector& faults);

}  // namespace hil::bench
