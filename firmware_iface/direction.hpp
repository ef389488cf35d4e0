#pragma once
// Which way a frame or a group of values travels between the bench and the firmware.

#include <cstdint>

namespace hil::fwif {

enum class Direction : std::uint8_t { ToFirmware, FromFirmware };

}  // namespace hil::fwif
