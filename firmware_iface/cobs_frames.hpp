#pragma once
// The compact binary framing of CAN frames on a serial line (docs/link_framing.md): a packet of
// frame records and a CRC-16, COBS-encoded and ended by a 0 byte. A record is a 2-byte header
// (11-bit id, length code, long-form flag) and the data; the long form adds flags and a 32-bit id
// for extended, remote and FD frames. Pure byte handling; CobsTransport moves it over a line.
// The firmware's side (firmware/targets/stm32f4/link_codecs.cpp) is written apart, against the
// same document: the two check each other.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/can_frame.hpp"

namespace hil::fwif {

inline constexpr std::size_t kCobsMaxPacket = 254;  // bytes of records + CRC before COBS (one code block)

// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor).
std::uint16_t crc16Ccitt(std::span<const std::uint8_t> bytes);

// Packs `frames` (all sendable) into as few packets as fit kCobsMaxPacket, appends each encoded
// with its 0 delimiter to `out`, and returns how many packets that was.
std::size_t encodeCobsPackets(std::span<const CanFrame> frames, std::string& out);

// Splits a byte stream at 0 bytes and decodes each packet. A packet that fails its CRC, ends in
// the middle of a record, has a record no bus carries or runs past the longest packet counts as
// one bad packet and yields no frames; empty packets (0 0: a resynchronisation) are ignored.
class CobsReader {
 public:
  struct Result {
    std::size_t frames = 0;       // appended to the output
    std::size_t bad_packets = 0;  // dropped whole
  };
  Result feed(std::string_view bytes, std::vector<CanFrame>& out);

 private:
  bool decodePacket(std::vector<CanFrame>& out) const;

  std::vector<std::uint8_t> encoded_;  // the packet so far, without its delimiter
  bool overflow_ = false;
};

}  // namespace hil::fwif
