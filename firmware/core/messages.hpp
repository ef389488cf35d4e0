#pragma once
// The robot.dbc messages the firmware sends and reads. Their structs, pack() and parse() are
// generated from firmware_iface/robot.dbc at build time (robot_messages.hpp, `hil_dbc generate
// --lang cpp`), never written by hand; tests/firmware/messages_test.cpp checks them against the
// bench's codec message by message. Values are physical, in the DBC's units. The names below
// are the firmware's own for the value tables it works with.

#include "firmware/core/robot_messages.hpp"

namespace fw::msg {

using State = FwState::State;              // the mission's states
using Command = BenchControl::Command;     // what the bench asks for
using FixQuality = GnssStatus::Quality;    // of the GNSS fix

}  // namespace fw::msg
