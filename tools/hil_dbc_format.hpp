#pragma once
// hil_dbc's verbs on any DBC file: the warnings `check` prints, `format` (a canonical DBC on
// stdout) and `sample` (random frames, decoded, for cross-checks with other tools).

#include <cstdint>
#include <string>

#include "firmware_iface/dbc.hpp"

namespace hil::tools {

// One line per tolerated irregularity, "file:line:column: reason [tolerance]", then the count.
void printWarnings(const fwif::Dbc& dbc);
int formatDbc(const std::string& path);
// `count` frames of random bytes per message; JSON lines with every present signal's value.
int sampleDbc(const std::string& path, int count, std::uint64_t seed);

}  // namespace hil::tools
