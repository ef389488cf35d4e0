#include "firmware_iface/cobs_frames.hpp"

#include <array>

namespace hil::fwif {
namespace {

constexpr std::uint16_t kLongForm = 0x8000;
enum Flag : std::uint8_t { kExtended = 1, kRemote = 2, kFd = 4, kBrs = 8 };

bool shortForm(const CanFrame& f) { return !f.extended && !f.rtr && !f.fd; }

// The bytes of one record for a sendable frame.
std::size_t recordSize(const CanFrame& f) { return (shortForm(f) ? 2 : 7) + (f.rtr ? 0 : f.len); }

void appendRecord(const CanFrame& f, std::vector<std::uint8_t>& p) {
  const auto header = static_cast<std::uint16_t>((shortForm(f) ? f.id : 0) | dlcFor(f.len) << 11 | (shortForm(f) ? 0 : kLongForm));
  p.push_back(static_cast<std::uint8_t>(header));
  p.push_back(static_cast<std::uint8_t>(header >> 8));
  if (!shortForm(f)) {
    p.push_back(static_cast<std::uint8_t>((f.extended ? kExtended : 0) | (f.rtr ? kRemote : 0) | (f.fd ? kFd : 0) | (f.brs ? kBrs : 0)));
    for (int shift = 0; shift < 32; shift += 8) p.push_back(static_cast<std::uint8_t>(f.id >> shift));
  }
  if (!f.rtr) p.insert(p.end(), f.data.begin(), f.data.begin() + f.len);
}

// COBS: each run of non-zero bytes is preceded by its length + 1; a packet under 255 bytes
// needs exactly one extra byte.
void appendCobs(std::span<const std::uint8_t> p, std::string& out) {
  std::size_t code_at = out.size();
  out.push_back('\0');
  std::uint8_t code = 1;
  for (std::uint8_t b : p) {
    if (b == 0) {
      out[code_at] = static_cast<char>(code);
      code_at = out.size();
      out.push_back('\0');
      code = 1;
    } else {
      out.push_back(static_cast<char>(b));
      ++code;
    }
  }
  out[code_at] = static_cast<char>(code);
  out.push_back('\0');  // the delimiter
}

void finishPacket(std::vector<std::uint8_t>& p, std::string& out) {
  const std::uint16_t crc = crc16Ccitt(p);
  p.push_back(static_cast<std::uint8_t>(crc >> 8));
  p.push_back(static_cast<std::uint8_t>(crc));
  appendCobs(p, out);
  p.clear();
}

// Undoes COBS; false when a code points past the end.
bool uncobs(std::span<const std::uint8_t> in, std::vector<std::uint8_t>& out) {
  std::size_t i = 0;
  while (i < in.size()) {
    const std::uint8_t code = in[i++];
    if (code == 0 || i + code - 1 > in.size()) return false;
    out.insert(out.end(), in.begin() + static_cast<std::ptrdiff_t>(i), in.begin() + static_cast<std::ptrdiff_t>(i + code - 1));
    i += code - 1u;
    if (code < 0xFF && i < in.size()) out.push_back(0);
  }
  return true;
}

}  // namespace

std::uint16_t crc16Ccitt(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ b << 8);
    for (int k = 0; k < 8; ++k) crc = static_cast<std::uint16_t>(crc & 0x8000 ? crc << 1 ^ 0x1021 : crc << 1);
  }
  return crc;
}

std::size_t encodeCobsPackets(std::span<const CanFrame> frames, std::string& out) {
  std::vector<std::uint8_t> p;
  p.reserve(kCobsMaxPacket);
  std::size_t packets = 0;
  for (const CanFrame& f : frames) {
    if (!p.empty() && p.size() + recordSize(f) + 2 > kCobsMaxPacket) finishPacket(p, out), ++packets;
    appendRecord(f, p);
  }
  if (!p.empty()) finishPacket(p, out), ++packets;
  return packets;
}

bool CobsReader::decodePacket(std::vector<CanFrame>& out) const {
  std::vector<std::uint8_t> p;
  if (!uncobs(encoded_, p) || p.size() < 4) return false;
  const std::size_t end = p.size() - 2;
  if (crc16Ccitt(std::span(p).first(end)) != (p[end] << 8 | p[end + 1])) return false;
  const std::size_t first = out.size();
  for (std::size_t i = 0; i < end;) {
    if (end - i < 2) return out.resize(first), false;
    const auto header = static_cast<std::uint16_t>(p[i] | p[i + 1] << 8);
    i += 2;
    CanFrame f;
    f.len = kDlcLengths[header >> 11 & 0xF];
    if (header & kLongForm) {
      if (end - i < 5) return out.resize(first), false;
      const std::uint8_t flags = p[i];
      f.extended = flags & kExtended, f.rtr = flags & kRemote, f.fd = flags & kFd, f.brs = flags & kBrs;
      f.id = static_cast<std::uint32_t>(p[i + 1] | p[i + 2] << 8 | p[i + 3] << 16) | static_cast<std::uint32_t>(p[i + 4]) << 24;
      i += 5;
    } else {
      f.id = header & 0x7FF;
    }
    const std::size_t data = f.rtr ? 0 : f.len;
    if (!sendable(f) || end - i < data) return out.resize(first), false;
    std::copy(p.begin() + static_cast<std::ptrdiff_t>(i), p.begin() + static_cast<std::ptrdiff_t>(i + data), f.data.begin());
    i += data;
    out.push_back(f);
  }
  return true;
}

CobsReader::Result CobsReader::feed(std::string_view bytes, std::vector<CanFrame>& out) {
  Result r;
  const std::size_t before = out.size();
  for (char c : bytes) {
    const auto b = static_cast<std::uint8_t>(c);
    if (b != 0) {
      if (encoded_.size() < kCobsMaxPacket + 1) encoded_.push_back(b);
      else overflow_ = true;
      continue;
    }
    if (overflow_ || (!encoded_.empty() && !decodePacket(out))) ++r.bad_packets;
    encoded_.clear();
    overflow_ = false;
  }
  r.frames = out.size() - before;
  return r;
}

}  // namespace hil::fwif
