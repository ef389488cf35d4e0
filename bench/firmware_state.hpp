#pragma once
// What the firmware has told the bench, decoded once per frame by the closed loop: each frame
// with its group and values (for taps that look at every frame), and the latest of each report
// (state with the time it was entered, pose estimate, loop timing) with the command counts.

#include <cstdint>
#include <optional>

#include "common/sim_time.hpp"
#include "firmware_iface/bench_groups_views.hpp"
#include "firmware_iface/bench_signals.hpp"
#include "firmware_iface/can_frame.hpp"

namespace hil::bench {

struct DecodedFrame {
  fwif::Group group;
  fwif::GroupValues values;
  const fwif::CanFrame* frame;  // the frame itself, for evidence
  SimTime at;                   // when it arrived: its stop in lockstep, its receive time in real time

  // The frame's values by name when it is of View's group (fwif::views::WheelCmd, …).
  template <class View>
  std::optional<View> as() const {
    if (group != View::kGroup) return std::nullopt;
    return View::from(values);
  }
};

struct FirmwareState {
  using State = fwif::views::FwState::State;
  std::optional<fwif::views::FwState> state;        // the latest FW_STATE
  std::optional<fwif::views::PoseEst> pose;         // the latest POSE_EST
  std::optional<fwif::views::LoopTiming> loop_timing;  // the latest LOOP_TIMING
  SimTime state_since;  // when FW_STATE.State last changed (valid with `state`)
  std::uint64_t wheel_commands = 0, mech_commands = 0, unknown_frames = 0, bad_frames = 0;

  bool in(State s) const { return state && state->state == s; }
};

}  // namespace hil::bench
