// Prints the determinism scenario's hashes, so a test can compare runs in separate processes.
#include <cstdio>
#include <cstdlib>

#include "determinism_scenario.hpp"

int main(int argc, char** argv) {
  const std::uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1;
  const auto r = hil::plant::testing::runDeterminismScenario(seed);
  std::printf("%016llx %016llx\n", static_cast<unsigned long long>(r.final_truth_hash),
              static_cast<unsigned long long>(r.history_hash));
  return 0;
}
