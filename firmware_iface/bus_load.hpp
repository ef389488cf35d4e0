#pragma once
// Bus load of a catalogue: worst-case wire bits per frame (with bit stuffing) times the rate of
// every periodic message (GenMsgCycleTime, × HilMaxPerCycle for messages sent in bursts).

#include <string>
#include <vector>

#include "firmware_iface/dbc.hpp"

namespace hil::fwif {

// Worst-case bits of a classic CAN data frame with `bytes` of payload, including the 3-bit
// interframe space (Davis, Burns, Bril, Lukkien 2007: g + 8s + 13 + ⌊(g + 8s − 1)/4⌋ with
// g = 34 for 11-bit and 54 for 29-bit identifiers).
int worstCaseFrameBits(int bytes, bool extended);

struct MessageLoad {
  std::string name;
  double frames_per_s = 0.0;
  int bits_per_frame = 0;
};

struct BusLoad {
  double bits_per_s = 0.0;
  double fraction = 0.0;             // of the bit rate
  std::vector<MessageLoad> periodic; // messages with a cycle time
  std::vector<std::string> event;    // messages without one (sent on events), not counted
};

// Throws std::invalid_argument for CAN FD messages (their bit timing is not modelled here).
BusLoad nominalBusLoad(const Dbc& dbc, double bitrate);

}  // namespace hil::fwif
