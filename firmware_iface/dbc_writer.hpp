#pragma once
// DBC writer: a catalogue as a canonical DBC file (`hil_dbc format`): the sections in a fixed
// order, ids with the extended flag, numbers in their shortest exact form, strings escaped the
// way the reader reads them. Parsing the output gives back the same catalogue (lines, file name
// and warnings aside). What the catalogue does not model (environment variables, signal groups,
// relations, node attributes) is not written.

#include <string>

#include "firmware_iface/dbc.hpp"

namespace hil::fwif {

std::string writeDbc(const Dbc& dbc);

}  // namespace hil::fwif
