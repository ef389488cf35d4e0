#pragma once
// The Lawicel SLCAN ASCII protocol, as CANable/USBtin adapters and slcand speak it: frames
// t/T (data), r/R (remote), d/D/b/B (CAN FD without/with bit-rate switch), commands (O, C, Sn,
// V, N, F, Zn, …) ended by '\r', answered by '\r' (ok) or BELL (error). Pure text handling;
// SlcanTransport moves it over a serial line.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/can_frame.hpp"

namespace hil::fwif {

// The line for a frame, '\r' included.
std::string encodeSlcan(const CanFrame& f);

struct SlcanLine {
  enum class Kind : std::uint8_t {
    Frame,    // a CAN frame
    Command,  // anything else starting with a letter (O, C, S6, V, z, Z, …): `text` holds it
    Ok,       // an empty line: the '\r' acknowledgement
    Bell,     // BELL: the peer refused the last command
    Bad,      // malformed: counted as a protocol error
  };
  Kind kind = Kind::Bad;
  CanFrame frame;
  std::string text;
};

// Parses one line without its terminator. Accepts an optional 4-hex-digit timestamp after a
// frame's data (adapters add it after "Z1").
SlcanLine parseSlcan(std::string_view line);

// Splits a byte stream into lines at '\r' (and BELL). A line longer than kMaxLine, or one with
// bytes that are not printable ASCII, comes out as Bad once, without ever growing the buffer.
class SlcanReader {
 public:
  static constexpr std::size_t kMaxLine = 200;  // an FD frame with a timestamp is 138 characters
  void feed(std::string_view bytes, std::vector<SlcanLine>& out);

 private:
  std::string line_;
  bool overflow_ = false;
};

// The S command's digit for a bit rate (bit/s), or -1 when SLCAN has none for it.
int slcanBitrateCode(long bitrate);

}  // namespace hil::fwif
