#pragma once
// The injector: the scenario's faults, registered as interceptors at the run loop's boundaries
// (fault_injection/boundaries.hpp) — the schedule after each plant step, the sensor faults on
// samples, the frame faults on both directions of the link, the actuator faults on commands,
// the line faults on the serial lines beside the link (NMEA).
// Each fault has its own random stream ("fault.<index>") from the run seed. With no fault
// defined every interceptor returns at once; with none active the data pass untouched. Every
// window that opened is listed for the report.

#include <cstdint>
#include <vector>

#include "fault_injection/actuator_faults.hpp"
#include "fault_injection/boundaries.hpp"
#include "fault_injection/fault_schedule.hpp"
#include "fault_injection/frame_faults.hpp"
#include "fault_injection/line_faults.hpp"
#include "fault_injection/sensor_faults.hpp"

namespace hil::faults {

class FaultInjector {
 public:
  // `firmware_reset`: the BENCH_CONTROL Reset frame a firmware-reset fault sends, encoded by
  // the bench's catalogue.
  FaultInjector(const std::vector<FaultDef>& faults, std::uint64_t seed, const fwif::CanFrame& firmware_reset);
  FaultInjector(const FaultInjector&) = delete;  // the boundary parts point at schedule_
  FaultInjector& operator=(const FaultInjector&) = delete;

  // Registers every part at its boundary; `boundaries` must not outlive this injector.
  void attach(Boundaries& boundaries);

  bool empty() const { return schedule_.empty(); }
  const std::vector<AppliedWindow>& windows() const { return schedule_.windows(); }

 private:
  FaultSchedule schedule_;
  SensorFaults sensors_;
  FrameFaults to_firmware_, from_firmware_;
  ActuatorFaults actuators_;
  LineFaults lines_;
};

}  // namespace hil::faults
