#pragma once
// Vector ASC, the text log CANalyzer and CANoe read, in the layout can-utils' log2asc writes: a
// "date" header with the run's start (UTC), "base hex  timestamps absolute", then a line per
// frame with its time in seconds from the start, its channel (1: bench → firmware, sent by the
// bench, "Tx"; 2: firmware → bench, "Rx"), identifier ("x" for extended), "d LEN BYTES" or
// "r LEN" for a remote frame, and CAN FD frames as "CANFD" lines. Whole lines, buffered.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "common/sim_time.hpp"
#include "firmware_iface/can_frame.hpp"

namespace hil::fwif {

class AscWriter {
 public:
  // `start_unix_s`: the wall time of simulated time 0, for the header. Throws std::runtime_error
  // when the file cannot be created.
  AscWriter(const std::filesystem::path& path, std::int64_t start_unix_s);
  ~AscWriter();
  AscWriter(const AscWriter&) = delete;
  AscWriter& operator=(const AscWriter&) = delete;

  void write(SimTime t, int channel, bool tx, const CanFrame& frame);
  bool flush();  // false when a write failed (a full disk)

 private:
  std::FILE* f_;
  std::string pending_;
  bool ok_ = true;
};

}  // namespace hil::fwif
