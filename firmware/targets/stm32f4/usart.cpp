#include "firmware/targets/stm32f4/usart.hpp"

#include "firmware/targets/stm32f4/registers.hpp"

namespace stm32 {
namespace {

auto& kSr = reg<0x40011000>();
auto& kDr = reg<0x40011004>();
auto& kCr1 = reg<0x4001100C>();
auto& kNvicIser1 = reg<0xE000E104>();

constexpr std::uint32_t kOre = 1u << 3, kRxne = 1u << 5, kTxe = 1u << 7;
constexpr std::uint32_t kUe = 1u << 13, kRxneie = 1u << 5, kTe = 1u << 3, kRe = 1u << 2;
constexpr unsigned kRing = 4096;  // bytes: a latched stop's inputs are a few hundred

volatile std::uint8_t g_ring[kRing];
volatile unsigned g_head = 0, g_tail = 0;  // the interrupt writes tail, the main loop head
volatile std::uint32_t g_dropped = 0;
volatile std::uint32_t g_overruns = 0;

}  // namespace

void usartStart() {
  kCr1 = kUe | kTe | kRe | kRxneie;
  kNvicIser1 = 1u << (37 - 32);
}

bool usartRead(std::uint8_t& byte) {
  if (g_head == g_tail) return false;
  byte = g_ring[g_head % kRing];
  g_head = g_head + 1;
  return true;
}

bool usartHasData() { return g_head != g_tail; }

void usartWrite(const char* bytes, int n) {
  for (int i = 0; i < n; ++i) {
    while ((kSr & kTxe) == 0) {
    }
    kDr = static_cast<std::uint8_t>(bytes[i]);
  }
}

std::uint32_t usartDropped() { return g_dropped; }
std::uint32_t usartOverruns() { return g_overruns; }

}  // namespace stm32

// One byte an interrupt: a second byte raises it again. Under QEMU each register access takes
// the emulator's global lock from its I/O thread, so the status register is read once. An
// overrun (a byte lost in the USART itself; QEMU never sets it) is counted, and SR then DR clears
// it; DR then holds a byte only if RXNE was set too, so a stale one is never stored.
extern "C" void USART1_IRQHandler() {
  using namespace stm32;
  const std::uint32_t sr = kSr;
  if ((sr & (kRxne | kOre)) == 0) return;
  const auto b = static_cast<std::uint8_t>(kDr);
  if ((sr & kOre) != 0) g_overruns = g_overruns + 1;
  if ((sr & kRxne) == 0) return;
  if (g_tail - g_head < kRing) {
    g_ring[g_tail % kRing] = b;
    g_tail = g_tail + 1;
  } else {
    g_dropped = g_dropped + 1;
  }
}
