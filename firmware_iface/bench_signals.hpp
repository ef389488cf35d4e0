#pragma once
// The bench's side of the interface: every value the bench sends to or reads from a firmware,
// grouped as the bench produces and consumes them (one group = one DBC message), each with its
// canonical unit and its place in hilbench's own catalogue, robot.dbc. A firmware with its own
// catalogue binds these names to its messages through a signal map (signal_map.hpp).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "firmware_iface/direction.hpp"

namespace hil::fwif {

enum class Group : std::uint8_t {
  Sync, BenchControl, Encoders, ImuAccel, ImuGyro, ImuHeading, LaserStart, LaserEnd, GnssFix, GnssStatus,
  CameraFrame, CameraDetection,                                       // bench → firmware
  WheelCmd, MechCmd, StepDone, FwState, PoseEst, LoopTiming,         // firmware → bench
};
inline constexpr std::size_t kGroupCount = 18;
inline constexpr std::size_t kMaxGroupSignals = 8;

struct BenchSignal {
  std::string_view name;        // "wheel_cmd.left_rpm"
  std::string_view unit;        // canonical unit of the bench value
  std::string_view dbc_signal;  // its signal in robot.dbc
};

struct GroupInfo {
  Group group;
  std::string_view name;         // "wheel_cmd"
  Direction direction;
  std::string_view dbc_message;  // its message in robot.dbc
  std::span<const BenchSignal> signals;
};

std::span<const GroupInfo> groups();
const GroupInfo& info(Group g);
std::optional<Group> groupNamed(std::string_view name);

// Values of one group, in the order of GroupInfo::signals.
using GroupValues = std::array<double, kMaxGroupSignals>;

}  // namespace hil::fwif
