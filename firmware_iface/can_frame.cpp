#include "firmware_iface/can_frame.hpp"

#include <algorithm>
#include <cstdio>

namespace hil::fwif {

bool CanFrame::operator==(const CanFrame& o) const {
  return id == o.id && extended == o.extended && rtr == o.rtr && fd == o.fd && brs == o.brs && len == o.len &&
         std::equal(data.begin(), data.begin() + len, o.data.begin());
}

bool validLength(std::uint8_t len, bool fd) {
  if (len <= 8) return true;
  if (!fd) return false;
  return len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 || len == 64;
}

bool sendable(const CanFrame& f) {
  return validLength(f.len, f.fd) && !(f.rtr && f.fd) && f.id <= (f.extended ? 0x1FFFFFFFu : 0x7FFu);
}

std::uint8_t dlcFor(std::size_t bytes) {
  std::uint8_t code = 0;
  while (code < 15 && kDlcLengths[code] < bytes) ++code;
  return code;
}

static const char kHex[] = "0123456789ABCDEF";

std::string toCandump(const CanFrame& f) {
  char id[16];
  std::snprintf(id, sizeof id, f.extended ? "%08X" : "%03X", static_cast<unsigned>(f.id));
  std::string s = id;
  s += '#';
  if (f.fd) {
    s += '#';
    s += kHex[f.brs ? 1 : 0];
  } else if (f.rtr) {
    s += 'R';
    if (f.len > 0) s += kHex[f.len];  // newer candump writes the requested length: 123#R4
    return s;
  }
  appendHex(s, payload(f));
  return s;
}

void appendHex(std::string& out, std::span<const std::uint8_t> bytes, char separator) {
  for (const std::uint8_t b : bytes) {
    if (separator != '\0') out += separator;
    out += kHex[b >> 4];
    out += kHex[b & 0xF];
  }
}

static int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::optional<CanFrame> fromCandump(std::string_view text) {
  const auto hash = text.find('#');
  if (hash != 3 && hash != 8) return std::nullopt;
  CanFrame f;
  f.extended = hash == 8;
  for (std::size_t i = 0; i < hash; ++i) {
    const int v = hexValue(text[i]);
    if (v < 0) return std::nullopt;
    f.id = (f.id << 4) | static_cast<std::uint32_t>(v);
  }
  if (f.id > (f.extended ? 0x1FFFFFFFu : 0x7FFu)) return std::nullopt;
  std::string_view rest = text.substr(hash + 1);
  if (!rest.empty() && rest[0] == 'R') {
    f.rtr = true;
    if (rest.size() == 1) return f;
    const int len = hexValue(rest[1]);
    if (rest.size() != 2 || len < 0 || len > 8) return std::nullopt;
    f.len = static_cast<std::uint8_t>(len);
    return f;
  }
  if (!rest.empty() && rest[0] == '#') {
    if (rest.size() < 2) return std::nullopt;
    const int flags = hexValue(rest[1]);
    if (flags < 0) return std::nullopt;
    f.fd = true;
    f.brs = (flags & 1) != 0;
    rest = rest.substr(2);
  }
  if (rest.size() % 2 != 0 || rest.size() / 2 > (f.fd ? 64u : 8u)) return std::nullopt;
  f.len = static_cast<std::uint8_t>(rest.size() / 2);
  if (!validLength(f.len, f.fd)) return std::nullopt;
  for (std::size_t i = 0; i < f.len; ++i) {
    const int hi = hexValue(rest[2 * i]), lo = hexValue(rest[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    f.data[i] = static_cast<std::uint8_t>(hi << 4 | lo);
  }
  return f;
}

}  // namespace hil::fwif
