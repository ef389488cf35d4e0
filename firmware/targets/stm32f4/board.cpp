#include "firmware/targets/stm32f4/board.hpp"

#include "firmware/targets/stm32f4/registers.hpp"

extern "C" std::uint32_t _sstack, _estack;  // the linker script's stack limit and top

namespace stm32 {
namespace {

auto& kSysTickCtrl = reg<0xE000E010>();
auto& kSysTickLoad = reg<0xE000E014>();
auto& kSysTickVal = reg<0xE000E018>();
auto& kDemcr = reg<0xE000EDFC>();
auto& kIcsr = reg<0xE000ED04>();
auto& kDwtCtrl = reg<0xE0001000>();
auto& kDwtCyccnt = reg<0xE0001004>();

constexpr std::uint32_t kTicksPerMs = kCoreHz / 1000;
constexpr std::uint32_t kSysTickOn = 0x7, kSysTickOff = 0x6;  // processor clock, interrupt, ENABLE
constexpr std::uint32_t kPaint = 0xA5A5A5A5u;

volatile std::uint32_t g_millis = 0;
CycleSource g_source = CycleSource::SysTick;

}  // namespace

void startSysTick() {
  kSysTickLoad = kTicksPerMs - 1;
  kSysTickVal = 0;
  kSysTickCtrl = kSysTickOn;
  kDemcr = kDemcr | (1u << 24);  // TRCENA: the DWT on
  kDwtCyccnt = 0;
  kDwtCtrl = kDwtCtrl | 1u;  // CYCCNTENA
  const std::uint32_t before = kDwtCyccnt;
  for (int i = 0; i < 100; ++i) asm volatile("nop");
  g_source = kDwtCyccnt != before ? CycleSource::Dwt : CycleSource::SysTick;
}

std::uint32_t millis() { return g_millis; }

// Milliseconds and SysTick counts into the current one, read together: with interrupts off, a
// reload whose interrupt is still pending (ICSR.PENDSTSET) counts as the millisecond it begins.
struct Now {
  std::uint32_t ms, into;  // counts since that millisecond began
};
Now now() {
  asm volatile("cpsid i" ::: "memory");
  std::uint32_t ms = g_millis;
  const std::uint32_t val = kSysTickVal;
  const bool pending = (kIcsr & (1u << 26)) != 0;
  asm volatile("cpsie i" ::: "memory");
  if (pending && val > kTicksPerMs / 2) ++ms;
  return {ms, kTicksPerMs - 1 - val};
}

std::uint64_t micros() {
  const Now n = now();
  return std::uint64_t{n.ms} * 1000 + n.into / (kTicksPerMs / 1000);
}

std::uint32_t cycles() {
  if (g_source == CycleSource::Dwt) return kDwtCyccnt;
  const Now n = now();
  return n.ms * kTicksPerMs + n.into;
}

CycleSource cycleSource() { return g_source; }

std::uint32_t stackHighWater() {
  const std::uint32_t* p = &_sstack;
  while (*p == kPaint) ++p;  // the lowest word the stack ever wrote
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&_estack) - reinterpret_cast<std::uintptr_t>(p));
}

void sleepUntil(bool (*ready)()) {
  asm volatile("cpsid i" ::: "memory");
  if (!ready()) {
    kSysTickCtrl = kSysTickOff;  // the count holds
    asm volatile("dsb\n wfi" ::: "memory");  // a pending interrupt wakes it even while masked
    kSysTickCtrl = kSysTickOn;
  }
  asm volatile("cpsie i" ::: "memory");  // the interrupt that woke it runs now
}

}  // namespace stm32

extern "C" void SysTick_Handler() { stm32::g_millis = stm32::g_millis + 1; }
