// hil_stm32f4_firmware.elf: the reference firmware on the STM32F407, its link on USART1 (SLCAN or binary),
// driven in lockstep by the bench (`hilbench run --firmware qemu:build/stm32f4/hil_stm32f4_firmware.elf`).
// The core lives in static storage; a BENCH_CONTROL Reset constructs it afresh there, as a
// reset would leave a microcontroller's RAM, and its lockstep loop declares its delivery again.

#include <new>

#include "firmware/core/firmware.hpp"
#include "firmware/core/run_loops.hpp"
#include "firmware/targets/stm32f4/board.hpp"
#include "firmware/targets/stm32f4/usart_link_hal.hpp"
#include "firmware/targets/stm32f4/usart.hpp"

namespace {

stm32::UsartLinkHal g_hal;  // SLCAN or binary, as the bench speaks
const fw::RobotConfig g_config{};
alignas(fw::Firmware) unsigned char g_core[sizeof(fw::Firmware)];  // ~24 KB, constructed in place

}  // namespace

int main() {
  stm32::startSysTick();
  stm32::usartStart();
  auto* core = new (g_core) fw::Firmware(g_config, g_hal);
  fw::LockstepLoop loop(g_hal);  // latched delivery, declared before the first STEP_DONE
  for (;;) {
    if (loop.poll(*core) == 0) {
      stm32::holdTime();  // before the answer: nothing after it counts in the next cycle's times
      g_hal.flush();  // the step's answer, STEP_DONE last (one packet in the binary framing)
      stm32::sleepUntil(stm32::usartHasData);  // until the next byte
    }
    if (core->resetRequested()) {
      core->~Firmware();
      core = new (g_core) fw::Firmware(g_config, g_hal);
      loop.restarted();
    }
  }
}
