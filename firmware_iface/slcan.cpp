#include "firmware_iface/slcan.hpp"

#include <cstdio>

namespace hil::fwif {

namespace {

constexpr char kHex[] = "0123456789ABCDEF";

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool hexNumber(std::string_view s, std::uint32_t& v) {
  v = 0;
  for (char c : s) {
    const int d = hexDigit(c);
    if (d < 0) return false;
    v = v << 4 | static_cast<std::uint32_t>(d);
  }
  return !s.empty();
}

}  // namespace

std::string encodeSlcan(const CanFrame& f) {
  char kind;
  if (f.fd) kind = f.brs ? 'b' : 'd';
  else kind = f.rtr ? 'r' : 't';
  std::string s(1, f.extended ? static_cast<char>(kind - 32) : kind);  // upper case: extended
  char id[9];
  std::snprintf(id, sizeof id, f.extended ? "%08X" : "%03X", static_cast<unsigned>(f.id));
  s += id;
  s += kHex[dlcFor(f.len) & 0xF];
  if (!f.rtr)
    for (std::size_t i = 0; i < f.len; ++i) {
      s += kHex[f.data[i] >> 4];
      s += kHex[f.data[i] & 0xF];
    }
  s += '\r';
  return s;
}

SlcanLine parseSlcan(std::string_view line) {
  SlcanLine out;
  if (line.empty()) {
    out.kind = SlcanLine::Kind::Ok;
    return out;
  }
  const char k = line[0];
  const bool frame_kind = k == 't' || k == 'T' || k == 'r' || k == 'R' || k == 'd' || k == 'D' || k == 'b' || k == 'B';
  if (!frame_kind) {
    const bool letter = (k >= 'A' && k <= 'Z') || (k >= 'a' && k <= 'z');
    out.kind = letter ? SlcanLine::Kind::Command : SlcanLine::Kind::Bad;
    out.text = std::string(line);
    return out;
  }
  CanFrame& f = out.frame;
  f.extended = k >= 'A' && k <= 'Z';
  f.rtr = k == 'r' || k == 'R';
  f.fd = k == 'd' || k == 'D' || k == 'b' || k == 'B';
  f.brs = k == 'b' || k == 'B';
  const std::size_t id_len = f.extended ? 8 : 3;
  if (line.size() < 1 + id_len + 1) return out;  // Bad
  if (!hexNumber(line.substr(1, id_len), f.id) || f.id > (f.extended ? 0x1FFFFFFFu : 0x7FFu)) return out;
  const int code = hexDigit(line[1 + id_len]);
  if (code < 0 || (!f.fd && code > 8)) return out;
  f.len = kDlcLengths[code];  // classic: 0–8, the code itself
  const std::size_t data_chars = f.rtr ? 0 : 2u * f.len;
  const std::size_t rest = line.size() - (2 + id_len);
  if (rest != data_chars && rest != data_chars + 4) return out;  // optional timestamp
  for (std::size_t i = 0; i < data_chars / 2; ++i) {
    const int hi = hexDigit(line[2 + id_len + 2 * i]), lo = hexDigit(line[3 + id_len + 2 * i]);
    if (hi < 0 || lo < 0) return out;
    f.data[i] = static_cast<std::uint8_t>(hi << 4 | lo);
  }
  std::uint32_t stamp = 0;
  if (rest == data_chars + 4 && !hexNumber(line.substr(2 + id_len + data_chars), stamp)) return out;
  out.kind = SlcanLine::Kind::Frame;
  return out;
}

void SlcanReader::feed(std::string_view bytes, std::vector<SlcanLine>& out) {
  for (char c : bytes) {
    if (c == '\r' || c == '\n' || c == '\a') {
      if (overflow_) {
        out.push_back({SlcanLine::Kind::Bad, {}, "line too long or not printable"});
      } else if (c == '\a') {
        if (!line_.empty()) out.push_back(parseSlcan(line_));
        out.push_back({SlcanLine::Kind::Bell, {}, {}});
      } else if (c == '\r' || !line_.empty()) {  // a lone '\n' (after '\r') is not an ack
        out.push_back(parseSlcan(line_));
      }
      line_.clear();
      overflow_ = false;
      continue;
    }
    if (overflow_) continue;
    if (line_.size() >= kMaxLine || c < 0x20 || c > 0x7E) {
      overflow_ = true;  // reported once, at the end of the line
      line_.clear();
      continue;
    }
    line_ += c;
  }
}

int slcanBitrateCode(long bitrate) {
  constexpr long kRates[] = {10000, 20000, 50000, 100000, 125000, 250000, 500000, 800000, 1000000};
  for (int i = 0; i < 9; ++i)
    if (kRates[i] == bitrate) return i;
  return -1;
}

}  // namespace hil::fwif
