#pragma once
// The STM32F407's core peripherals the firmware uses, as QEMU's netduinoplus2 models them:
// SysTick (the time base: its 24-bit down-counter, no interrupt), the cycle counter (DWT_CYCCNT
// where it counts, else SysTick: cycleSource() says which) and the stack's high-water mark by
// painting. No clock set-up: QEMU's RCC is a stub whose ready bits never rise, so the core runs
// at its reset clock.

#include <cstdint>

namespace stm32 {

inline constexpr std::uint32_t kCoreHz = 168000000;  // the F407 at full speed (QEMU's model clock)

enum class CycleSource : std::uint8_t { Dwt, SysTick };

void startSysTick();                // free-running at the core clock, no interrupt
std::uint64_t micros();             // from SysTick's counts (main loop only, as cycles())
std::uint32_t cycles();             // free-running, wraps at 32 bits
CycleSource cycleSource();          // which counter cycles() reads (decided by startSysTick)
std::uint32_t stackHighWater();     // bytes of stack ever used (painted at reset)

// SysTick stops here and starts again, cleared, at the next read of the time (micros, cycles),
// which go on from where they stood. A lockstep firmware holds the time as soon as a step is
// done, before its answer goes out: what it does while the bench's next bytes arrive, as the
// host's timing has it, then counts nowhere, and since QEMU's SysTick takes its phase, to a
// fraction of a count, from its start, a control cycle's counts depend on that cycle's
// instructions alone (LOOP_TIMING and KERNEL_TIMING repeat run to run). Only a lockstep firmware,
// whose time comes from SYNC, may do so: the time stands still until the next read, and cycles()
// (where it reads SysTick) counts the cycles between those, which is what a loop's budget measures.
void holdTime();

// Sleeps (WFI) until an interrupt, unless `ready()` already holds; checked with interrupts masked,
// so a byte arriving between the check and the WFI still wakes it. It holds the time first: under
// QEMU's `-icount sleep=off` a pending SysTick makes an idle guest's clock jump to it at once (its
// reload is a timer even without its interrupt), so a sleeping guest would spin through them and
// hold up the USART's bytes (BENCHMARKS.md, "Under QEMU").
void sleepUntil(bool (*ready)());

}  // namespace stm32
