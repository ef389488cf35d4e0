// Fuzz target: the DBC reader (lenient and strict) and its writer. Any text is either read or
// refused with a DbcError naming the file; what is read, once written, reads back and writes the
// same text again (the writer loses nothing the reader accepted, and writes only what it reads).
#include <algorithm>
#include <cstdio>

#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/dbc_writer.hpp"
#include "firmware_iface/robot_dbc.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

std::vector<std::string> seeds() {
  std::vector<std::string> out{std::string(fwif::robotDbcText())};
  for (const std::string& f : filesIn(HIL_SOURCE_DIR "/tests/firmware_iface/dbc", ".dbc")) out.push_back(readFile(f));
  out.push_back(readFile(HIL_SOURCE_DIR "/tests/firmware_iface/user_ecu.dbc"));
  return out;
}

}  // namespace hil::fuzz

namespace {

void roundTrip(const hil::fwif::Dbc& dbc) {
  using namespace hil::fwif;
  const std::string text = writeDbc(dbc);
  Dbc again;
  try {
    again = parseDbc(text, "written.dbc");
  } catch (const DbcError& e) {
    std::fprintf(stderr, "%s\n--- written:\n%s\n", e.what(), text.c_str());
    hil::fuzz::require(false, "a DBC the reader accepted, once written, must read back");
  }
  hil::fuzz::require(again.messages.size() == dbc.messages.size(), "the written DBC reads back to as many messages");
  const std::string twice = writeDbc(again);
  if (twice != text) {
    const auto at = static_cast<std::size_t>(std::mismatch(text.begin(), text.end(), twice.begin(), twice.end()).first - text.begin());
    const std::size_t from = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
    std::fprintf(stderr, "written once:  %s\nwritten twice: %s\n", text.substr(from, text.find('\n', at) - from).c_str(),
                 twice.substr(from, twice.find('\n', at) - from).c_str());
  }
  hil::fuzz::require(twice == text, "writing a DBC read back from the writer gives the same text");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::fwif;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const bool strict : {false, true}) {
    try {
      roundTrip(parseDbc(text, "fuzz.dbc", DbcOptions{.strict = strict}));
    } catch (const DbcError& e) {
      hil::fuzz::require(e.file() == "fuzz.dbc" && !e.reason().empty(), "a DbcError names the file and a reason");
    }
  }
  return 0;
}
