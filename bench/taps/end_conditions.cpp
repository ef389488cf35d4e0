#include "bench/taps/end_conditions.hpp"

#include "bench/checks/check.hpp"

namespace hil::bench {

void StandbyEnd::observe(const Observation& o) {
  const bool standby = o.firmware.state && (*o.firmware.state)[0] == kStateStandby;
  ended_ = standby && o.t - o.firmware.state_since >= after_;
}

}  // namespace hil::bench
