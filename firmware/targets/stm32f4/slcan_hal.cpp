#include "firmware/targets/stm32f4/slcan_hal.hpp"

#include "firmware/targets/stm32f4/board.hpp"
#include "firmware/targets/stm32f4/usart.hpp"

namespace stm32 {
namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// `n` hex digits at `p` into `out`; false when one is not a hex digit.
bool hexValue(const char* p, int n, std::uint32_t& out) {
  out = 0;
  for (int i = 0; i < n; ++i) {
    const int d = hexDigit(p[i]);
    if (d < 0) return false;
    out = out << 4 | static_cast<std::uint32_t>(d);
  }
  return true;
}

constexpr char kHex[] = "0123456789ABCDEF";

}  // namespace

std::uint64_t SlcanHal::micros() { return stm32::micros(); }
std::uint32_t SlcanHal::cycles() { return stm32::cycles(); }
std::uint32_t SlcanHal::cyclesPerMicrosecond() { return kCoreHz / 1000000; }

bool SlcanHal::receive(fw::Frame& out) {
  std::uint8_t b = 0;
  while (usartRead(b)) {
    if (b != '\r') {
      if (len_ < static_cast<int>(sizeof line_)) line_[len_++] = static_cast<char>(b);
      else overlong_ = true;
      continue;
    }
    const bool frame = !overlong_ && len_ > 0 && (line_[0] == 't' || line_[0] == 'T');
    const bool ok = frame && parse(out);
    if (frame && !ok) ++bad_lines_;
    if (!frame && !overlong_ && len_ > 0) usartWrite("\r", 1);  // an adapter command: acknowledged
    if (overlong_) ++bad_lines_;
    len_ = 0;
    overlong_ = false;
    if (ok) return true;
  }
  return false;
}

bool SlcanHal::parse(fw::Frame& out) {
  const bool extended = line_[0] == 'T';
  const int id_digits = extended ? 8 : 3;
  std::uint32_t id = 0, dlc = 0;
  if (len_ < 1 + id_digits + 1 || !hexValue(line_ + 1, id_digits, id) || !hexValue(line_ + 1 + id_digits, 1, dlc) || dlc > 8)
    return false;
  if (len_ != 1 + id_digits + 1 + 2 * static_cast<int>(dlc)) return false;
  out = fw::Frame{};
  out.id = id;
  out.extended = extended;
  out.len = static_cast<std::uint8_t>(dlc);
  for (std::uint32_t i = 0; i < dlc; ++i) {
    std::uint32_t byte = 0;
    if (!hexValue(line_ + 2 + id_digits + 2 * i, 2, byte)) return false;
    out.data[i] = static_cast<std::uint8_t>(byte);
  }
  return true;
}

bool SlcanHal::transmit(const fw::Frame& f) {
  char text[28];
  int n = 0;
  text[n++] = f.extended ? 'T' : 't';
  for (int shift = f.extended ? 28 : 8; shift >= 0; shift -= 4) text[n++] = kHex[(f.id >> shift) & 0xF];
  text[n++] = kHex[f.len & 0xF];
  for (int i = 0; i < f.len && i < 8; ++i) {
    text[n++] = kHex[f.data[i] >> 4];
    text[n++] = kHex[f.data[i] & 0xF];
  }
  text[n++] = '\r';
  usartWrite(text, n);
  return true;
}

}  // namespace stm32
