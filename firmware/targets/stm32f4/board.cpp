#include "firmware/targets/stm32f4/board.hpp"

#include "firmware/targets/stm32f4/registers.hpp"

extern "C" std::uint32_t _sstack, _estack;  // the linker script's stack limit and top

namespace stm32 {
namespace {

auto& kSysTickCtrl = reg<0xE000E010>();
auto& kSysTickLoad = reg<0xE000E014>();
auto& kSysTickVal = reg<0xE000E018>();
auto& kDemcr = reg<0xE000EDFC>();
auto& kDwtCtrl = reg<0xE0001000>();
auto& kDwtCyccnt = reg<0xE0001004>();

// SysTick free-running from its 24-bit reload, without its interrupt: an interrupt landing inside
// a measured span would add its cycles there or not, as the host's timing of the bytes decides,
// and LOOP_TIMING would then differ run to run.
constexpr std::uint32_t kReload = 0xFFFFFF;
constexpr std::uint32_t kPeriod = kReload + 1;  // counts from one reload to the next
static_assert(kPeriod == 1u << 24, "sysTickCounts masks with kReload: a power-of-two period");
constexpr std::uint32_t kEnable = 1u << 0, kClockSource = 1u << 2;  // SysTick CTRL; TICKINT (bit 1) stays 0
constexpr std::uint32_t kSysTickOn = kClockSource | kEnable, kSysTickOff = kClockSource;  // the processor clock
constexpr std::uint32_t kPaint = 0xA5A5A5A5u;

CycleSource g_source = CycleSource::SysTick;
bool g_ticking = false;             // SysTick counting: from startSysTick, or the first read after holdTime
std::uint64_t g_counted = 0;        // SysTick counts to g_last, summed (the counter runs down)
std::uint32_t g_last = kPeriod;     // the last value read; 0 read as kPeriod, the same under the mask

// Starts SysTick from a cleared counter (it reloads at its next count). Cleared, not resumed:
// QEMU's counter takes its phase, to a fraction of a count, from the moment it starts and the count
// it starts from, so a cleared start leaves nothing of what came before in the counts that follow.
void startCounting() {
  kSysTickVal = 0;
  kSysTickCtrl = kSysTickOn;
  g_last = kPeriod;
  g_ticking = true;
}

// SysTick counts, summed, from the main loop only. A wrap between two reads is taken as one:
// reads must come less than 2^24 cycles (100 ms) of running apart, which the 5 ms control cycle
// and the self-test's kernels, each well under that, keep.
std::uint64_t sysTickCounts() {
  if (!g_ticking) startCounting();
  const std::uint32_t raw = kSysTickVal;
  const std::uint32_t val = raw == 0 ? kPeriod : raw;
  g_counted += (g_last - val) & kReload;
  g_last = val;
  return g_counted;
}

}  // namespace

void startSysTick() {
  kSysTickLoad = kReload;
  startCounting();
  kDemcr = kDemcr | (1u << 24);  // TRCENA: the DWT on
  kDwtCyccnt = 0;
  kDwtCtrl = kDwtCtrl | 1u;  // CYCCNTENA
  const std::uint32_t before = kDwtCyccnt;
  for (int i = 0; i < 100; ++i) asm volatile("nop");
  g_source = kDwtCyccnt != before ? CycleSource::Dwt : CycleSource::SysTick;
}

std::uint64_t micros() { return sysTickCounts() / (kCoreHz / 1000000); }

std::uint32_t cycles() {
  if (g_source == CycleSource::Dwt) return kDwtCyccnt;
  return static_cast<std::uint32_t>(sysTickCounts());
}

CycleSource cycleSource() { return g_source; }

std::uint32_t stackHighWater() {
  const std::uint32_t* p = &_sstack;
  while (*p == kPaint) ++p;  // the lowest word the stack ever wrote
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&_estack) - reinterpret_cast<std::uintptr_t>(p));
}

void holdTime() {
  if (g_ticking) kSysTickCtrl = kSysTickOff;  // until the next read of the time starts it afresh
  g_ticking = false;
}

void sleepUntil(bool (*ready)()) {
  holdTime();
  asm volatile("cpsid i" ::: "memory");
  if (!ready()) asm volatile("dsb\n wfi" ::: "memory");  // a pending interrupt wakes it even while masked
  asm volatile("cpsie i" ::: "memory");  // the interrupt that woke it runs now
}

}  // namespace stm32
