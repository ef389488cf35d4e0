#include "bench/taps/end_conditions.hpp"


namespace hil::bench {

void StandbyEnd::observe(const Observation& o) {
  ended_ = o.firmware.in(FirmwareState::State::Standby) && o.t - o.firmware.state_since >= after_;
}

}  // namespace hil::bench
