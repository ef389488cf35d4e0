#pragma once
// Faults at the sensor-sample boundary: the samples the sensors published, as the firmware
// should get them — dropped, stuck, noisy, biased, drifting, delayed, thinned, garbage,
// intermittent; camera ghosts and misses, GNSS jumps and fix loss, encoder slip. A sample hit
// by several faults gets them in definition order; a dropped one meets no later fault.

#include <deque>
#include <vector>

#include "fault_injection/boundaries.hpp"
#include "fault_injection/fault_schedule.hpp"

namespace hil::faults {

class SensorFaults final : public SampleInterceptor {
 public:
  explicit SensorFaults(FaultSchedule& schedule) : schedule_(schedule) {}
  void samples(SimTime t, std::vector<sensors::SensorSample>& samples) override;

 private:
  bool pass(sensors::SensorSample& s, SimTime t, SimTime& delay);  // false: dropped
  void release(SimTime t, std::vector<sensors::SensorSample>& out);

  FaultSchedule& schedule_;
  struct Held {
    SimTime due;
    sensors::SensorSample sample;
  };
  std::deque<Held> delayed_;
};

}  // namespace hil::faults
