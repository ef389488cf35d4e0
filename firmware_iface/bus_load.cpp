#include "firmware_iface/bus_load.hpp"

#include <stdexcept>

namespace hil::fwif {

int worstCaseFrameBits(int bytes, bool extended) {
  const int g = extended ? 54 : 34;
  return g + 8 * bytes + 13 + (g + 8 * bytes - 1) / 4;
}

BusLoad nominalBusLoad(const Dbc& dbc, double bitrate) {
  BusLoad load;
  for (const Message& m : dbc.messages) {
    if (m.dlc > 8) throw std::invalid_argument("bus load: " + m.name + " is a CAN FD message");
    const int cycle = dbc.cycleTimeMs(m);
    if (cycle <= 0) {
      load.event.push_back(m.name);
      continue;
    }
    int burst = 1;
    if (const auto v = dbc.attribute(m, "HilMaxPerCycle"))
      if (const auto* n = std::get_if<std::int64_t>(&*v)) burst = static_cast<int>(*n);
    MessageLoad ml{m.name, 1000.0 / cycle * burst, worstCaseFrameBits(m.dlc, m.extended)};
    load.bits_per_s += ml.frames_per_s * ml.bits_per_frame;
    load.periodic.push_back(ml);
  }
  load.fraction = load.bits_per_s / bitrate;
  return load;
}

}  // namespace hil::fwif
