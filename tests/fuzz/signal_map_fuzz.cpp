// Fuzz target: the signal-map loader and binding a map to a DBC (a firmware brought with its
// own catalogue). A map is read or refused with a ConfigError naming the file; a map that reads
// binds to the user ECU's DBC and to robot.dbc, or is refused with a ConfigError.
#include <string>

#include "common/error.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/signal_map.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

// The YAML examples in docs/signal_map.md, and the map of the user ECU.
std::vector<std::string> seeds() {
  std::vector<std::string> out;
  const std::string doc = readFile(HIL_SOURCE_DIR "/docs/signal_map.md");
  for (std::size_t at = doc.find("```yaml\n"); at != std::string::npos; at = doc.find("```yaml\n", at)) {
    at += 8;
    const std::size_t end = doc.find("```", at);
    out.push_back(doc.substr(at, end - at));
  }
  require(!out.empty(), "docs/signal_map.md has YAML examples");
  return out;
}

}  // namespace hil::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::fwif;
  static const Dbc user = loadDbc(HIL_SOURCE_DIR "/tests/firmware_iface/user_ecu.dbc");
  static const Dbc robot = parseDbc(robotDbcText(), "robot.dbc");
  try {
    const SignalMap map = parseSignalMap({reinterpret_cast<const char*>(data), size}, "fuzz.yaml");
    for (const Dbc* dbc : {&user, &robot}) {
      try {
        const Catalogue cat(*dbc, map);
        hil::fuzz::require(cat.carries(Group::WheelCmd), "a catalogue that binds carries the wheel command");
      } catch (const hil::ConfigError&) {
      }
    }
  } catch (const hil::ConfigError& e) {
    hil::fuzz::require(std::string_view(e.what()).starts_with("fuzz.yaml"), "a bad map's error names the file");
  }
  return 0;
}
