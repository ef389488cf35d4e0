#pragma once
// The firmware's two framings of CAN frames on its USART, written against docs/link_framing.md
// apart from the bench's codecs (firmware_iface/slcan.cpp, cobs_frames.cpp), so each checks the
// other: SLCAN lines ("t1233DEAD01\r") and the compact binary form (COBS packets of frame
// records with a CRC-16, ended by 0). Both are fed a byte at a time, as the USART delivers them,
// and keep only fixed buffers: no heap, nothing that depends on the board.

#include <cstdint>

#include "firmware/core/frame.hpp"

namespace stm32 {

// SLCAN: frames t/T. A line that is a command (an adapter's O, C, Sn, …) asks for an
// acknowledgement ("\r"); a malformed, overlong or unprintable line is counted and skipped.
class SlcanDecoder {
 public:
  enum class Got : std::uint8_t { Nothing, Frame, Command };
  Got push(std::uint8_t byte, fw::Frame& out);
  std::uint32_t badLines() const { return bad_; }

 private:
  bool parse(fw::Frame& out) const;

  char line_[40];  // the longest frame line: T + 8 + 1 + 16 = 26 characters
  int len_ = 0;
  bool overlong_ = false, unprintable_ = false;  // the line so far: bad either way
  std::uint32_t bad_ = 0;
};
inline constexpr int kSlcanMaxLine = 27;  // bytes encodeSlcan writes at most
int encodeSlcan(const fw::Frame& f, char* out);

// COBS packets. push() returns true when a byte completes a packet that passed its CRC; its
// frames then come out of next() one by one, until the next push(). A corrupt packet (CRC, a
// record cut short or one no bus carries) is counted and dropped whole; a record the firmware
// has no frame for (remote, FD) is counted and skipped.
class CobsDecoder {
 public:
  bool push(std::uint8_t byte);
  bool next(fw::Frame& out);
  std::uint32_t badPackets() const { return bad_; }
  std::uint32_t unsupported() const { return unsupported_; }

 private:
  struct Record {
    unsigned header = 0;
    std::uint32_t id = 0;
    std::uint8_t flags = 0;
    int len = 0, data_at = 0, size = 0;  // bytes: payload, where it starts, the whole record
  };
  bool decode();
  bool record(int at, Record& r) const;

  std::uint8_t encoded_[255];  // one packet as received, without its delimiter
  std::uint8_t packet_[254];   // decoded: records and CRC
  int encoded_len_ = 0, packet_len_ = 0, pos_ = 0;
  bool overflow_ = false;
  std::uint32_t bad_ = 0, unsupported_ = 0;
};
// A packet of several frames being sent: records are added until one no longer fits, then
// finish() writes the packet (CRC, COBS, delimiter) and starts the next. Batching a lockstep
// step's answer so costs one CRC and two framing bytes instead of four bytes a frame.
class CobsPacker {
 public:
  static constexpr int kMaxRecords = 252;  // bytes: records and CRC fit COBS's 254 with one code
  static constexpr int kMaxPacket = 256;   // bytes finish() writes at most
  bool add(const fw::Frame& f);            // false, unchanged, when its record does not fit
  int finish(std::uint8_t* out);           // bytes written; 0 when nothing was added
  bool empty() const { return len_ == 0; }

 private:
  std::uint8_t records_[kMaxRecords];
  int len_ = 0;
};
inline constexpr int kCobsMaxFrame = 20;  // bytes encodeCobs writes at most (long form, 8 data)
int encodeCobs(const fw::Frame& f, std::uint8_t* out);  // a packet of one frame (the tests' reference)

std::uint16_t crc16Ccitt(const std::uint8_t* bytes, int n);

}  // namespace stm32
