#pragma once
// A memory-mapped 32-bit register at a fixed address: `auto& kSr = reg<0x40011000>();`.

#include <cstdint>

namespace stm32 {

template <std::uintptr_t kAddress>
volatile std::uint32_t& reg() {
  return *reinterpret_cast<volatile std::uint32_t*>(kAddress);
}

}  // namespace stm32
