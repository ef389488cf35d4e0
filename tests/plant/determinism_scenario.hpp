#pragma once
// A busy 60 s plant run for determinism tests: scattered balls, obstacles, an open-loop drive
// program that sweeps the field, the brush, the turntable and serve cycles.

#include <cstdint>

namespace hil::plant::testing {

struct DeterminismResult {
  std::uint64_t final_truth_hash;  // hashTruth() after the last step
  std::uint64_t history_hash;      // every 100th truth hash and every event along the way
  int captured;
  int launched;
  int collisions;
};

DeterminismResult runDeterminismScenario(std::uint64_t seed);

}  // namespace hil::plant::testing
