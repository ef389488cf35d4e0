#include "fault_injection/injector.hpp"

namespace hil::faults {

FaultInjector::FaultInjector(const std::vector<FaultDef>& faults, std::uint64_t seed, const fwif::CanFrame& firmware_reset)
    : schedule_(faults, seed),
      sensors_(schedule_),
      to_firmware_(schedule_, Target::ToFirmware, firmware_reset),
      from_firmware_(schedule_, Target::FromFirmware),
      actuators_(schedule_),
      lines_(schedule_) {}

void FaultInjector::attach(Boundaries& b) {
  b.plant_step.push_back(&schedule_);
  b.sensor_sample.push_back(&sensors_);
  b.frame_to_firmware.push_back(&to_firmware_);
  b.frame_from_firmware.push_back(&from_firmware_);
  b.actuator.push_back(&actuators_);
  b.serial_line.push_back(&lines_);
}

}  // namespace hil::faults
