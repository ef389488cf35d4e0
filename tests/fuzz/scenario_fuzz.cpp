// Fuzz target: the scenario loader — YAML, `extends:` (against the shipped scenarios), every
// definition's validate(), the catalogue it names. A text is either a scenario or refused with
// a ConfigError that says where; never a crash, a hang or another exception.
#include <string>

#include "bench/scenario.hpp"
#include "common/error.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  for (const std::string& f : filesIn(HIL_SOURCE_DIR "/bench/scenarios", ".yaml")) out.push_back(readFile(f));
  out.push_back("extends: smoke.yaml\nduration: 1 s\nplant: {balls: {scatter: {count: 3}}}\n");
  return out;
}

}  // namespace hil::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)hil::bench::parseScenario({reinterpret_cast<const char*>(data), size}, "fuzz.yaml", HIL_SOURCE_DIR "/bench/scenarios");
  } catch (const hil::ConfigError& e) {
    hil::fuzz::require(std::string_view(e.what()).find(".yaml") != std::string_view::npos ||
                           std::string_view(e.what()).find(".dbc") != std::string_view::npos,
                       "a bad scenario's error names the file it is in");
  }
  return 0;
}
