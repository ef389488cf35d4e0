#pragma once
// hilbench's own catalogue, firmware_iface/robot.dbc, built into the binaries (robot_dbc.cpp is
// made from it by CMake) so that the bench needs no data files at run time.

#include <string_view>

namespace hil::fwif {

// The text of the built-in robot.dbc.
std::string_view robotDbcText();

}  // namespace hil::fwif
