// Reset and fault handling for the STM32F407: the vector table, the reset handler (FPU on before
// any float instruction, .data copied, .bss zeroed, the stack painted for its high-water mark,
// static constructors run, then main) and a fault handler that reports the fault registers on
// the host's console and exits with status 3, so that a faulting firmware ends its run at once.

#include <cstdint>

#include "firmware/targets/stm32f4/registers.hpp"
#include "firmware/targets/stm32f4/semihosting.hpp"

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _sstack, _estack;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void Reset_Handler();
void Fault_Handler();
void Default_Handler();
void USART1_IRQHandler() __attribute__((weak, alias("Default_Handler")));
}

namespace {

constexpr int kIrqs = 82;  // the F407's interrupt lines
constexpr int kUsart1Irq = 37;

struct VectorTable {
  std::uint32_t* initial_sp;
  void (*handlers[15 + kIrqs])();
};

constexpr VectorTable makeTable() {
  VectorTable t{&_estack, {}};
  for (auto& h : t.handlers) h = Default_Handler;
  t.handlers[0] = Reset_Handler;
  for (int i = 1; i <= 5; ++i) t.handlers[i] = Fault_Handler;  // NMI, HardFault, MemManage, BusFault, UsageFault
  t.handlers[15 + kUsart1Irq] = USART1_IRQHandler;
  return t;
}

}  // namespace

__attribute__((section(".isr_vector"), used)) const VectorTable g_vectors = makeTable();

extern "C" void Reset_Handler() {
  stm32::reg<0xE000ED88>() |= 0xFu << 20;  // CPACR: CP10 and CP11 full access (the FPU)
  asm volatile("dsb\n isb" ::: "memory");
  const std::uint32_t* from = &_sidata;
  for (std::uint32_t* to = &_sdata; to < &_edata;) *to++ = *from++;
  for (std::uint32_t* p = &_sbss; p < &_ebss;) *p++ = 0;
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = &_sstack; p < sp - 16;) *p++ = 0xA5A5A5A5u;  // paint up to just below this frame
  for (auto** ctor = __init_array_start; ctor < __init_array_end; ++ctor) (**ctor)();
  stm32::hostExit(main());
}

extern "C" void Fault_Handler() {
  char b[24];
  stm32::hostWrite("FAULT: CFSR ");
  stm32::hostWrite(stm32::hex(stm32::reg<0xE000ED28>(), b));
  stm32::hostWrite(" HFSR ");
  stm32::hostWrite(stm32::hex(stm32::reg<0xE000ED2C>(), b));
  stm32::hostWrite(" MMFAR ");
  stm32::hostWrite(stm32::hex(stm32::reg<0xE000ED34>(), b));
  stm32::hostWrite(" BFAR ");
  stm32::hostWrite(stm32::hex(stm32::reg<0xE000ED38>(), b));
  stm32::hostWrite(" ICSR ");
  stm32::hostWrite(stm32::hex(stm32::reg<0xE000ED04>(), b));
  stm32::hostWrite("\n");
  stm32::hostExit(3);
}

extern "C" void Default_Handler() {
  stm32::hostWrite("FAULT: an interrupt without a handler\n");
  stm32::hostExit(3);
}
