#include "firmware/targets/link/linked_firmware.hpp"

namespace hil::fwlink {

LinkedFirmware::LinkedFirmware(fwif::Transport& link, const fw::RobotConfig& config, CycleClock clock,
                               fw::LockstepLoop::Delivery delivery)
    : config_(config),
      hal_(link, clock),
      core_(std::make_unique<fw::Firmware>(config_, hal_)),
      lockstep_(hal_, delivery),
      free_(hal_) {}

int LinkedFirmware::pollLockstep() {
  const int answered = lockstep_.poll(*core_);
  hal_.flush();  // the step's frames and STEP_DONE, in one go
  resetIfAsked();
  return answered;
}

std::uint32_t LinkedFirmware::pollFreeRunning() {
  const std::uint32_t next = free_.poll(*core_);
  hal_.flush();
  resetIfAsked();
  return next;
}

void LinkedFirmware::resetIfAsked() {
  if (!core_->resetRequested()) return;
  core_ = std::make_unique<fw::Firmware>(config_, hal_);
  lockstep_.restarted();
  free_.restarted(*core_);
  ++resets_;
}

}  // namespace hil::fwlink
