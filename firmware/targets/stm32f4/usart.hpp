#pragma once
// USART1 of the STM32F407 (QEMU's netduinoplus2: its first -serial), the firmware's link:
// received bytes go by interrupt into a ring buffer (a full ring drops and counts), sent bytes
// wait for TXE. No baud-rate set-up: QEMU's USART passes bytes at the host's pace.

#include <cstdint>

namespace stm32 {

void usartStart();                  // enables USART1 and its receive interrupt (IRQ 37)
bool usartRead(std::uint8_t& byte); // the next received byte, if any
bool usartHasData();                // a received byte waits in the ring
void usartWrite(const char* bytes, int n);
std::uint32_t usartDropped();       // bytes lost to a full ring
std::uint32_t usartOverruns();      // bytes lost in the USART before the interrupt read them

}  // namespace stm32
