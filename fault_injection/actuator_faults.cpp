#include "fault_injection/actuator_faults.hpp"

namespace hil::faults {

void ActuatorFaults::wheels(plant::WheelCommand& cmd) const {
  for (const ActiveFault& f : schedule_.faults()) {
    if (!f.active) continue;
    double* side = f.def.target == Target::LeftWheel ? &cmd.left_rpm : (f.def.target == Target::RightWheel ? &cmd.right_rpm : nullptr);
    if (side == nullptr) continue;
    if (f.def.mode == Mode::Stall) *side = 0.0;
    if (f.def.mode == Mode::Weaken) *side *= f.def.magnitude;
  }
}

void ActuatorFaults::mechanisms(plant::MechanismCommand& cmd) const {
  for (const ActiveFault& f : schedule_.faults()) {
    if (!f.active || f.def.mode != Mode::Jam) continue;
    if (f.def.target == Target::Collector) cmd.brush = false;
    if (f.def.target == Target::ServeMechanism) cmd.feed = false;
  }
}

}  // namespace hil::faults
