// Fuzz target: the compact binary framing (docs/link_framing.md) on both ends. The bench's
// reader (fed in chunks) and the firmware's decoder (a byte at a time, STM32F4 target) take the
// same byte stream: the firmware yields exactly the bench's classic data frames, in order —
// the two codecs were written apart against one document. What the bench decodes re-encodes to
// packets that decode to the same frames, none bad.
#include <algorithm>

#include "firmware/targets/stm32f4/link_codecs.hpp"
#include "firmware_iface/cobs_frames.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

std::vector<std::string> seeds() {
  using namespace hil::fwif;
  const std::vector<CanFrame> frames{
      {.id = 0x010, .len = 8, .data = {1, 2, 3, 4, 5}},
      {.id = 0x1ABCDE0F, .extended = true, .len = 3, .data = {9, 0, 9}},
      {.id = 0x7FF, .rtr = true, .len = 2},
      {.id = 0x200, .fd = true, .brs = true, .len = 12, .data = {0, 0, 0, 7}},
      {.id = 0x100, .len = 0},
  };
  std::string one, each;
  encodeCobsPackets(frames, one);
  for (const CanFrame& f : frames) encodeCobsPackets(std::span(&f, 1), each);
  return {one, each, std::string("\0\0", 2) + one};
}

}  // namespace hil::fuzz

namespace {

using hil::fwif::CanFrame;

std::vector<CanFrame> benchReads(std::string_view bytes) {
  hil::fwif::CobsReader reader;
  std::vector<CanFrame> out;
  std::size_t at = 0, chunk = 1;
  while (at < bytes.size()) {
    const std::size_t n = std::min(chunk, bytes.size() - at);
    reader.feed(bytes.substr(at, n), out);
    at += n;
    chunk = chunk * 3 % 17 + 1;
  }
  return out;
}

std::vector<CanFrame> firmwareReads(std::string_view bytes) {
  stm32::CobsDecoder decoder;
  std::vector<CanFrame> out;
  for (const char b : bytes) {
    if (!decoder.push(static_cast<std::uint8_t>(b))) continue;
    fw::Frame f;
    while (decoder.next(f)) {
      CanFrame c{.id = f.id, .extended = f.extended, .len = f.len};
      std::copy(f.data, f.data + f.len, c.data.begin());
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::fwif;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::vector<CanFrame> bench = benchReads(bytes);

  std::vector<CanFrame> classic;
  std::copy_if(bench.begin(), bench.end(), std::back_inserter(classic), [](const CanFrame& f) { return !f.rtr && !f.fd; });
  hil::fuzz::require(firmwareReads(bytes) == classic, "the firmware decodes the bench's classic data frames, no more, no fewer");

  for (const CanFrame& f : bench) hil::fuzz::require(sendable(f), "a decoded frame is one a link can carry");
  std::string again;
  encodeCobsPackets(bench, again);
  CobsReader reader;
  std::vector<CanFrame> back;
  const auto r = reader.feed(again, back);
  hil::fuzz::require(r.bad_packets == 0 && back == bench, "decoded frames re-encode to packets that decode to them");
  return 0;
}
