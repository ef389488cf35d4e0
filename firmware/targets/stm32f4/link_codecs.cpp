#include "firmware/targets/stm32f4/link_codecs.hpp"

namespace stm32 {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";
constexpr std::uint8_t kLengths[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
constexpr std::uint8_t kExtended = 1, kRemote = 2, kFd = 4;  // long-form record flags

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

}  // namespace

SlcanDecoder::Got SlcanDecoder::push(std::uint8_t b, fw::Frame& out) {
  if (b != '\r') {
    if (b < 0x20 || b > 0x7E) unprintable_ = true;  // SLCAN is printable ASCII: not a line of it
    if (len_ < static_cast<int>(sizeof line_)) line_[len_++] = static_cast<char>(b);
    else overlong_ = true;
    return Got::Nothing;
  }
  Got got = Got::Nothing;
  overlong_ = overlong_ || unprintable_;
  const bool frame = len_ > 0 && (line_[0] == 't' || line_[0] == 'T');
  if (overlong_ || (frame && !parse(out))) ++bad_;
  else if (frame) got = Got::Frame;
  else if (len_ > 0) got = Got::Command;
  len_ = 0;
  overlong_ = unprintable_ = false;
  return got;
}

bool SlcanDecoder::parse(fw::Frame& out) const {
  const bool extended = line_[0] == 'T';
  const int id_digits = extended ? 8 : 3;
  std::uint32_t id = 0, dlc = 0;
  if (len_ < 1 + id_digits + 1 || !hexValue(line_ + 1, id_digits, id) || !hexValue(line_ + 1 + id_digits, 1, dlc) || dlc > 8)
    return false;
  if (len_ != 1 + id_digits + 1 + 2 * static_cast<int>(dlc)) return false;
  if (id > (extended ? 0x1FFFFFFFu : 0x7FFu)) return false;  // no bus carries it (found by fuzzing)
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

int encodeSlcan(const fw::Frame& f, char* text) {
  int n = 0;
  text[n++] = f.extended ? 'T' : 't';
  for (int shift = f.extended ? 28 : 8; shift >= 0; shift -= 4) text[n++] = kHex[(f.id >> shift) & 0xF];
  text[n++] = kHex[f.len & 0xF];
  for (int i = 0; i < f.len && i < 8; ++i) {
    text[n++] = kHex[f.data[i] >> 4];
    text[n++] = kHex[f.data[i] & 0xF];
  }
  text[n++] = '\r';
  return n;
}

std::uint16_t crc16Ccitt(const std::uint8_t* p, int n) {
  std::uint16_t crc = 0xFFFF;  // CRC-16/CCITT-FALSE: poly 0x1021, no reflection, no final xor
  for (int i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ p[i] << 8);
    for (int k = 0; k < 8; ++k) crc = static_cast<std::uint16_t>((crc & 0x8000) != 0 ? (crc << 1) ^ 0x1021 : crc << 1);
  }
  return crc;
}

bool CobsDecoder::push(std::uint8_t b) {
  pos_ = packet_len_ = 0;  // a new byte: whatever next() had not handed out is gone
  if (b != 0) {
    if (encoded_len_ < static_cast<int>(sizeof encoded_)) encoded_[encoded_len_++] = b;
    else overflow_ = true;
    return false;
  }
  const bool empty = encoded_len_ == 0 && !overflow_;  // 0 0: a resynchronisation, no packet
  const bool ok = !empty && !overflow_ && decode();
  if (!empty && !ok) ++bad_;
  if (!ok) pos_ = packet_len_ = 0;  // a rejected packet yields nothing
  encoded_len_ = 0;
  overflow_ = false;
  return ok;
}

// COBS back to bytes, the CRC over the records (sent high byte first), then the records' bounds.
bool CobsDecoder::decode() {
  packet_len_ = pos_ = 0;
  for (int i = 0; i < encoded_len_;) {
    const int code = encoded_[i++];
    if (i + code - 1 > encoded_len_) return false;
    for (int k = 1; k < code; ++k) packet_[packet_len_++] = encoded_[i++];
    if (code < 0xFF && i < encoded_len_) packet_[packet_len_++] = 0;
  }
  if (packet_len_ < 4) return false;
  packet_len_ -= 2;
  const std::uint16_t crc = static_cast<std::uint16_t>(packet_[packet_len_] << 8 | packet_[packet_len_ + 1]);
  if (crc16Ccitt(packet_, packet_len_) != crc) return false;
  Record r;  // whole records only, or none of them
  for (int at = 0; at < packet_len_; at += r.size)
    if (!record(at, r)) return false;
  return true;
}

// The record at packet_[at]: its header, flags and length; false when it runs past the records.
bool CobsDecoder::record(int at, Record& r) const {
  if (packet_len_ - at < 2) return false;
  r.header = static_cast<unsigned>(packet_[at] | packet_[at + 1] << 8);
  r.len = kLengths[r.header >> 11 & 0xF];
  const bool long_form = (r.header & 0x8000) != 0;
  r.flags = long_form ? packet_[at + 2] : 0;
  r.data_at = at + (long_form ? 7 : 2);
  r.size = r.data_at - at + ((r.flags & kRemote) != 0 ? 0 : r.len);
  if (r.data_at > packet_len_ || at + r.size > packet_len_) return false;
  // What no CAN bus carries makes the packet corrupt, as the bench's reader has it.
  const bool fd = (r.flags & kFd) != 0;
  if ((!fd && r.len > 8) || (fd && (r.flags & kRemote) != 0)) return false;
  r.id = !long_form ? r.header & 0x7FF
                     : static_cast<std::uint32_t>(packet_[at + 3] | packet_[at + 4] << 8 | packet_[at + 5] << 16) |
                           static_cast<std::uint32_t>(packet_[at + 6]) << 24;
  return r.id <= ((r.flags & kExtended) != 0 ? 0x1FFFFFFFu : 0x7FFu);
}

bool CobsDecoder::next(fw::Frame& out) {
  Record r;
  while (pos_ < packet_len_ && record(pos_, r)) {
    pos_ += r.size;
    if ((r.flags & (kRemote | kFd)) != 0) {
      ++unsupported_;  // no fw::Frame for it: a classic data frame is all the core handles
      continue;
    }
    out = fw::Frame{};
    out.extended = (r.flags & kExtended) != 0;
    out.id = r.id;
    out.len = static_cast<std::uint8_t>(r.len);
    for (int i = 0; i < r.len; ++i) out.data[i] = packet_[r.data_at + i];
    return true;
  }
  pos_ = packet_len_ = 0;
  return false;
}

bool CobsPacker::add(const fw::Frame& f) {
  const unsigned len = f.len <= 8 ? f.len : 8u;
  const int size = 2 + (f.extended ? 5 : 0) + static_cast<int>(len);
  if (len_ + size > kMaxRecords) return false;
  const unsigned header = (f.extended ? 0x8000u : f.id & 0x7FFu) | len << 11;
  records_[len_++] = static_cast<std::uint8_t>(header);
  records_[len_++] = static_cast<std::uint8_t>(header >> 8);
  if (f.extended) {
    records_[len_++] = kExtended;
    for (int shift = 0; shift < 32; shift += 8) records_[len_++] = static_cast<std::uint8_t>(f.id >> shift);
  }
  for (unsigned i = 0; i < len; ++i) records_[len_++] = f.data[i];
  return true;
}

int CobsPacker::finish(std::uint8_t* out) {
  if (len_ == 0) return 0;
  const std::uint16_t crc = crc16Ccitt(records_, len_);
  const std::uint8_t tail[2] = {static_cast<std::uint8_t>(crc >> 8), static_cast<std::uint8_t>(crc)};
  // COBS: each run of non-zero bytes is preceded by its length + 1; then the delimiter. A run
  // never exceeds 254 bytes (code 0xFF), as records and CRC hold at most 254.
  int m = 0, code_at = m++;
  std::uint8_t code = 1;
  for (int i = 0; i < len_ + 2; ++i) {
    const std::uint8_t b = i < len_ ? records_[i] : tail[i - len_];
    if (b == 0) {
      out[code_at] = code;
      code_at = m++;
      code = 1;
    } else {
      out[m++] = b;
      ++code;
    }
  }
  out[code_at] = code;
  out[m++] = 0;
  len_ = 0;
  return m;
}

int encodeCobs(const fw::Frame& f, std::uint8_t* out) {
  CobsPacker packet;
  packet.add(f);
  return packet.finish(out);
}

}  // namespace stm32
