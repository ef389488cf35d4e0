// Fuzz target: SLCAN on both ends of a serial line. The bench's reader splits any byte stream
// (fed in chunks of the sizes a read() returns) into lines; every frame line it accepts encodes
// back to a line that parses to the same frame. The firmware's decoder (STM32F4 target, fed a
// byte at a time as its USART interrupt does) never accepts a line the bench reads differently.
#include <algorithm>
#include <cstdio>

#include "firmware/targets/stm32f4/link_codecs.hpp"
#include "firmware_iface/robot_dbc.hpp"
#include "firmware_iface/slcan.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

std::vector<std::string> seeds() {
  using namespace hil::fwif;
  CanFrame classic{.id = 0x123, .len = 4, .data = {0xDE, 0xAD, 0xBE, 0xEF}};
  CanFrame extended{.id = 0x1ABCDE0F, .extended = true, .len = 8, .data = {1, 2, 3, 4, 5, 6, 7, 8}};
  CanFrame remote{.id = 0x7FF, .rtr = true, .len = 2};
  CanFrame fd{.id = 0x200, .fd = true, .brs = true, .len = 12};
  std::string stream = "C\rS6\rO\r";
  for (const CanFrame& f : {classic, extended, remote, fd}) stream += encodeSlcan(f);
  return {stream, "t0108112233445566778812AB\r\x07\r", "V\rN\rZ1\rt7FF0\r"};
}

}  // namespace hil::fuzz

namespace {

void benchReads(std::string_view bytes) {
  using namespace hil::fwif;
  SlcanReader reader;
  std::vector<SlcanLine> lines;
  std::size_t at = 0, chunk = 1;
  while (at < bytes.size()) {  // chunk sizes 1, 2, …, 7, 1, … as reads of a serial port come
    const std::size_t n = std::min(chunk, bytes.size() - at);
    reader.feed(bytes.substr(at, n), lines);
    at += n;
    chunk = chunk % 7 + 1;
  }
  for (const SlcanLine& l : lines) {
    if (l.kind != SlcanLine::Kind::Frame) continue;
    std::string again = encodeSlcan(l.frame);
    hil::fuzz::require(!again.empty() && again.back() == '\r', "an accepted frame encodes to a line");
    again.pop_back();
    const SlcanLine back = parseSlcan(again);
    hil::fuzz::require(back.kind == SlcanLine::Kind::Frame && back.frame == l.frame,
                       "a frame's SLCAN line parses back to the same frame");
  }
}

void firmwareReads(std::string_view bytes) {
  using namespace hil::fwif;
  stm32::SlcanDecoder decoder;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    fw::Frame got;
    const auto kind = decoder.push(static_cast<std::uint8_t>(bytes[i]), got);
    if (kind == stm32::SlcanDecoder::Got::Frame) {
      const std::string_view line = bytes.substr(line_start, i - line_start);
      const SlcanLine bench = parseSlcan(line);
      if (bench.kind != SlcanLine::Kind::Frame) std::fprintf(stderr, "line: %.*s\n", static_cast<int>(line.size()), line.data());
      hil::fuzz::require(bench.kind == SlcanLine::Kind::Frame, "a line the firmware takes as a frame the bench reads as one");
      hil::fuzz::require(bench.frame.id == got.id && bench.frame.extended == got.extended && bench.frame.len == got.len &&
                             std::equal(got.data, got.data + got.len, bench.frame.data.begin()),
                         "the firmware reads a frame line as the bench does");
    }
    if (bytes[i] == '\r') line_start = i + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  benchReads(bytes);
  firmwareReads(bytes);
  hil::fwif::parseSlcan(bytes);
  return 0;
}
