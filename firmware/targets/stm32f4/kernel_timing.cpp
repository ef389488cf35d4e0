#include "firmware/targets/stm32f4/kernel_timing.hpp"

#include "firmware/core/axis_kalman.hpp"
#include "firmware/core/nn_pid.hpp"
#include "firmware/core/planners.hpp"
#include "firmware/targets/stm32f4/board.hpp"

namespace stm32 {
namespace {

volatile float g_sink;  // keeps the measured work from being optimised away
fw::GaScratch g_ga_scratch;

template <typename Work>
std::uint32_t averageCycles(int calls, Work&& work) {
  const std::uint32_t start = cycles();
  for (int i = 0; i < calls; ++i) work(i);
  return (cycles() - start) / static_cast<std::uint32_t>(calls);
}

std::uint32_t networkCycles() {
  fw::NnPid pid(fw::NnPidDef{}, fw::trainedNnPidWeights());
  // Errors sweeping ±1 rad, so the activations see the range they see in a run.
  return averageCycles(1000, [&](int i) { g_sink = pid.update(static_cast<float>(i % 200 - 100) * 0.01f); });
}

std::uint32_t kalmanCycles() {
  fw::AxisKalman kf;
  return averageCycles(1000, [&](int i) {
    kf.predict(0.1f);
    kf.updatePosition(static_cast<float>(i) * 0.0025f);
    kf.updateVelocity(0.5f);
    g_sink = kf.position();
  });
}

std::uint32_t gaGenerationCycles() {
  // The 16 balls of paper_16_balls.yaml's field, roughly: a 10 m × 10 m court.
  fw::Point balls[16];
  fw::Rng field(16);
  for (auto& b : balls) b = {field.uniform() * 10.0f - 5.0f, field.uniform() * 10.0f - 5.0f};
  fw::Rng rng(1);
  fw::GaRun ga(g_ga_scratch);
  ga.begin(balls, 16, 8, fw::GaParams{}, rng);
  const std::uint32_t c = averageCycles(20, [&](int) { ga.advance(1); });
  g_sink = ga.best().length;
  return c;
}

}  // namespace

KernelTimings measureKernels() { return {networkCycles(), kalmanCycles(), gaGenerationCycles()}; }

}  // namespace stm32
