#pragma once
// When a sample is true and when it appears. Every sample carries both: its time of validity
// (exposure, measurement epoch) and its publish time (when the part hands it over, after its
// processing latency), plus a per-sensor sequence number.

#include <cstdint>

#include "common/sim_time.hpp"

namespace hil::sensors {

struct SampleStamp {
  SimTime valid;           // the truth it describes is the truth at this time
  SimTime published;       // valid + the part's latency
  std::uint32_t seq = 0;   // 0, 1, 2 … per sensor
};

}  // namespace hil::sensors
