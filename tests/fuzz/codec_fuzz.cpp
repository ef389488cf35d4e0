// Fuzz target: the signal codec's decode path and the catalogue's. The input is a DBC's text, a
// 0 byte, then frames (id index, length, data…). With a DBC that reads, every message's codec
// decodes every frame — odd layouts (signals past the end, 64-bit, big-endian across the
// frame, multiplexed) against short, long and FD payloads; the bench's own catalogue decodes
// the same frames as a firmware would send them. Nothing may read outside the frame, and a
// signal's raw value always fits its bit length.
#include <cstring>
#include <vector>

#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/robot_dbc.hpp"
#include "firmware_iface/signal_codec.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  const std::string frames("\x00\x08\x01\x02\x03\x04\x05\x06\x07\x08\x01\x03\xff\xff\xff\x02\x40", 17);
  for (const std::string& f : filesIn(HIL_SOURCE_DIR "/tests/firmware_iface/dbc", ".dbc"))
    out.push_back(readFile(f) + '\0' + frames);
  out.push_back(std::string(fwif::robotDbcText()) + '\0' + frames);
  return out;
}

}  // namespace hil::fuzz

namespace {

using hil::fwif::CanFrame;

std::vector<CanFrame> framesFrom(std::string_view bytes, std::size_t messages) {
  std::vector<CanFrame> out;
  std::size_t at = 0;
  while (at + 2 <= bytes.size()) {
    CanFrame f;
    const auto pick = static_cast<std::uint8_t>(bytes[at]);
    f.id = messages > 0 ? static_cast<std::uint32_t>(pick % messages) : pick;  // an index, mapped below
    f.len = static_cast<std::uint8_t>(static_cast<std::uint8_t>(bytes[at + 1]) % 65);
    f.fd = f.len > 8;
    at += 2;
    const std::size_t n = std::min<std::size_t>(f.len, bytes.size() - at);
    std::memcpy(f.data.data(), bytes.data() + at, n);
    at += n;
    out.push_back(f);
  }
  return out;
}

void decodeWith(const hil::fwif::Dbc& dbc, const std::vector<CanFrame>& frames) {
  std::vector<hil::fwif::SignalCodec> codecs;
  for (const auto& m : dbc.messages) codecs.emplace_back(m);
  std::vector<double> physical;
  for (CanFrame f : frames) {
    if (codecs.empty()) return;
    const auto& codec = codecs[f.id % codecs.size()];
    f.id = codec.message().id;
    f.extended = codec.message().extended;
    physical.assign(codec.size(), 0.0);
    codec.decode(f, physical);
    for (std::size_t s = 0; s < codec.size(); ++s) {
      const auto& sig = codec.message().signals[s];
      const std::int64_t raw = codec.raw(f, s);
      if (!sig.is_signed && sig.length < 64)
        hil::fuzz::require(raw >= 0 && static_cast<std::uint64_t>(raw) < (std::uint64_t{1} << sig.length),
                           "an unsigned signal's raw value fits its bit length");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::fwif;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view dbc_text = input.substr(0, nul);
  const std::string_view frame_bytes = nul == std::string_view::npos ? std::string_view{} : input.substr(nul + 1);
  try {
    const Dbc dbc = parseDbc(dbc_text, "fuzz.dbc");
    decodeWith(dbc, framesFrom(frame_bytes, dbc.messages.size()));
  } catch (const DbcError&) {
  }
  static const Catalogue robot = Catalogue::robot();
  for (CanFrame f : framesFrom(frame_bytes, 0)) {
    const auto& messages = robot.dbc().messages;
    f.id = messages[f.id % messages.size()].id;
    Group group{};
    GroupValues values{};
    (void)robot.decode(f, group, values);
  }
  return 0;
}
