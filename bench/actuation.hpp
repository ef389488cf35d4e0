#pragma once
// The firmware's frames → what the plant obeys. Each frame is decoded once, at the stop it
// arrived in, and the firmware's reports (state, pose, loop timing) update the loop's
// FirmwareState; wheel and mechanism commands pass the actuator boundary's interceptors and are
// applied at that stop's time. Frames the catalogue does not know are counted, never fatal.

#include <span>
#include <vector>

#include "bench/firmware_state.hpp"
#include "common/sim_time.hpp"
#include "fault_injection/boundaries.hpp"
#include "firmware_iface/catalogue.hpp"
#include "plant/plant.hpp"

namespace hil::bench {

// Decodes the firmware's `frames`, received at t (or each at `arrived[i]`, when given): the
// catalogue's into `decoded` (reports kept in `state`), the others (counted in `state` as
// unknown or malformed) into `undecodable`. Both point into `frames`.
void decodeFirmwareFrames(std::span<const fwif::CanFrame> frames, SimTime t, std::span<const SimTime> arrived,
                          const fwif::Catalogue& catalogue,
                          std::vector<DecodedFrame>& decoded, std::vector<const fwif::CanFrame*>& undecodable,
                          FirmwareState& state);
// Keeps a firmware report (FW_STATE, POSE_EST, LOOP_TIMING) received at t in `state`; other
// frames leave it as it is.
void keepReport(const DecodedFrame& d, SimTime t, FirmwareState& state);
// Applies the commands among `frames` to `plant` at time t, as the actuator interceptors of
// `at` let them through, and counts them in `state` (countCommands).
void applyFirmwareCommands(std::span<const DecodedFrame> frames, SimTime t, plant::Plant& plant, FirmwareState& state,
                           const faults::Boundaries& at);
// Counts the commands among `frames` (and groups no firmware sends) in `state`, as applying
// them does: what an offline re-check does instead of applying them.
void countCommands(std::span<const DecodedFrame> frames, FirmwareState& state);

}  // namespace hil::bench
