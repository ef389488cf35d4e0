// Fuzz target: the campaign loader and its expansion into runs (against the shipped scenarios).
// A text is a campaign whose runs expand, or is refused with a ConfigError naming the file.
#include <string>

#include "common/error.hpp"
#include "fault_injection/campaign.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  for (const std::string& f : filesIn(HIL_SOURCE_DIR "/fault_injection/campaigns", ".yaml")) out.push_back(readFile(f));
  return out;
}

}  // namespace hil::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::faults;
  try {
    const CampaignSpec c = parseCampaign({reinterpret_cast<const char*>(data), size}, "fuzz.yaml",
                                         HIL_SOURCE_DIR "/fault_injection/campaigns");
    if (c.scenarios.size() * c.seeds.size() * (c.fault_sets.size() + 1) <= 10000) {
      const auto runs = expand(c);
      hil::fuzz::require(c.sample > 0 || !runs.empty(), "a campaign that reads has runs");
      (void)shard(runs, 1, 2);
    }
  } catch (const hil::ConfigError& e) {
    hil::fuzz::require(std::string_view(e.what()).find("fuzz.yaml") != std::string_view::npos, "a bad campaign's error names the file");
  }
  return 0;
}
