#pragma once
// Faults at the actuator boundary: the firmware's commands as the actuators obey them — a wheel
// stalled (target 0) or weakened (target scaled), the collector brush or the serve feed rod
// jammed.

#include "fault_injection/boundaries.hpp"
#include "fault_injection/fault_schedule.hpp"

namespace hil::faults {

class ActuatorFaults final : public ActuatorInterceptor {
 public:
  explicit ActuatorFaults(const FaultSchedule& schedule) : schedule_(schedule) {}
  void wheels(plant::WheelCommand& cmd) const override;
  void mechanisms(plant::MechanismCommand& cmd) const override;

 private:
  const FaultSchedule& schedule_;
};

}  // namespace hil::faults
