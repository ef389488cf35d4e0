#include "tools/hil_dbc_format.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "common/random.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/dbc_writer.hpp"
#include "firmware_iface/signal_codec.hpp"

namespace hil::tools {

using namespace hil::fwif;

void printWarnings(const Dbc& dbc) {
  for (const DbcWarning& w : dbc.warnings) std::printf("warning: %s\n", describe(dbc, w).c_str());
  if (!dbc.warnings.empty())
    std::printf("%s: %zu tolerated irregularities (an error each with --strict)\n", dbc.file.c_str(),
                dbc.warnings.size());
}

int formatDbc(const std::string& path) {
  const Dbc dbc = loadDbc(path);
  for (const DbcWarning& w : dbc.warnings) std::fprintf(stderr, "warning: %s\n", describe(dbc, w).c_str());
  std::fputs(writeDbc(dbc).c_str(), stdout);
  return 0;
}

namespace {

void printFrame(const Message& m, const CanFrame& f) {
  std::string hex;
  char b[4];
  for (std::size_t i = 0; i < f.len; ++i) std::snprintf(b, sizeof b, "%02X", f.data[i]), hex += b;
  std::printf("{\"id\":%u,\"extended\":%s,\"data\":\"%s\",\"message\":\"%s\",\"signals\":{", f.id,
              f.extended ? "true" : "false", hex.c_str(), m.name.c_str());
  std::vector<double> values(m.signals.size());
  SignalCodec(m).decode(f, values);
  const char* sep = "";
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) continue;  // not selected by its multiplexor, or a NaN float
    const Signal& s = m.signals[k];
    // [value, Intel byte order, integer, minimum, maximum]: what the other tool can be held to
    std::printf("%s\"%s\":[%.17g,%d,%d,%.17g,%.17g]", sep, s.name.c_str(), values[k], s.order == ByteOrder::Intel,
                s.type == ValueType::Integer, s.minimum, s.maximum);
    sep = ",";
  }
  std::printf("}}\n");
}

}  // namespace

int sampleDbc(const std::string& path, int count, std::uint64_t seed) {
  const Dbc dbc = loadDbc(path);
  Rng rng(seed);
  for (const Message& m : dbc.messages)
    for (int i = 0; i < count; ++i) {
      CanFrame f;
      f.id = m.id;
      f.extended = m.extended;
      f.len = static_cast<std::uint8_t>(m.dlc);
      f.fd = m.dlc > 8;
      for (std::size_t k = 0; k < f.len; ++k) f.data[k] = static_cast<std::uint8_t>(rng.below(256));
      printFrame(m, f);
    }
  return 0;
}

}  // namespace hil::tools
