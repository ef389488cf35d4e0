#pragma once
// The bench's side of the interface: every value the bench sends to or reads from a firmware,
// grouped as the bench produces and consumes them (one group = one DBC message), each with its
// canonical unit and its place in hilbench's own catalogue, robot.dbc. A firmware with its own
// catalogue binds these names to its messages through a signal map (signal_map.hpp).
// The groups and their table are generated from robot.dbc at build time (`hil_dbc generate
// --lang bench`: bench_groups.hpp, bench_groups.cpp); typed views are in bench_groups_views.hpp.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "firmware_iface/bench_groups.hpp"
#include "firmware_iface/direction.hpp"

namespace hil::fwif {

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

// Every group, in Group's order (the generated table).
std::span<const GroupInfo> groups();

inline const GroupInfo& info(Group g) { return groups()[static_cast<std::size_t>(g)]; }

inline std::optional<Group> groupNamed(std::string_view name) {
  for (const GroupInfo& g : groups())
    if (g.name == name) return g.group;
  return std::nullopt;
}

// Values of one group, in the order of GroupInfo::signals.
using GroupValues = std::array<double, kMaxGroupSignals>;

}  // namespace hil::fwif
