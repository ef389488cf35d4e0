#pragma once
// The paper's real-time test (Table 7) on the emulated Cortex-M4F: the cost in cycles of one
// evaluation of the heading network, one Kalman step of one axis and one generation of the route
// GA for 16 balls, each the average of many calls, read from stm32::cycles(). Under
// `-icount shift=3` an instruction costs 8 ns, so the figures are the same run to run; what they
// say about a real F407 carries the icount error (docs/qemu.md).

#include <cstdint>

namespace stm32 {

struct KernelTimings {
  std::uint32_t network = 0;      // cycles, NnPid::update (the network, its gains and the PID law)
  std::uint32_t kalman = 0;       // cycles, AxisKalman predict + position and speed updates
  std::uint32_t ga_generation = 0;  // cycles, one GA generation: 16 balls, trips of 8, population 43
};

KernelTimings measureKernels();

}  // namespace stm32
