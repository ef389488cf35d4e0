// A firmware built to fault: it reads the F407's CCM RAM, which QEMU's netduinoplus2 does not
// map, so the access bus-faults (escalated to HardFault). The fault handler must report the fault
// registers and exit QEMU with status 3 (tests/firmware/stm32f4_self_test.sh checks it).

#include <cstdint>

int main() {
  const auto* ccm = reinterpret_cast<const volatile std::uint32_t*>(0x10000000);
  return static_cast<int>(*ccm);
}
