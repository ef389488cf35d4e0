// Fuzz target: the candump log reader (`hilbench check --log`, `hil_dbc decode`) and candump's
// compact frame form. A log is read or refused with a ConfigError naming the file and line;
// each frame read prints back, in the compact form, to text that reads to the same frame.
#include <fstream>

#include "common/error.hpp"
#include "firmware_iface/can_frame.hpp"
#include "firmware_iface/frame_log.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

std::vector<std::string> seeds() {
  return {"(0.000000) b2f 010#0000000000\n(0.001000) f2b 050#00000000E8030000\n",
          "(12.345678) b2f 1ABCDE0F#DEADBEEF\n(12.345679) f2b 123#R\n(13.000000) b2f 200##1AABBCCDD\n",
          "(1.5) can0 123#R4\n(2.000000) b2f 7FF#\n(3.000000) f2b 123#0"};
}

}  // namespace hil::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::fwif;
  static const std::string path = hil::fuzz::scratchFile(".log");
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    for (const LoggedFrame& l : readCandumpLog(path)) {
      hil::fuzz::require(l.time.count() >= 0, "a log's timestamp reads as a time not before 0");
      const auto back = fromCandump(toCandump(l.frame));
      hil::fuzz::require(back && *back == l.frame, "a logged frame prints to text that reads back to it");
    }
  } catch (const hil::ConfigError& e) {
    hil::fuzz::require(std::string_view(e.what()).starts_with(path), "a bad log's error names the file");
  }
  const auto f = fromCandump({reinterpret_cast<const char*>(data), size});
  if (f) {
    const auto back = fromCandump(toCandump(*f));
    hil::fuzz::require(back && *back == *f, "a frame in candump's form prints back to the same frame");
  }
  return 0;
}
