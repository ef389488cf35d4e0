#pragma once
// Frame logs of a run, both directions, in formats other tools read: candump's log format
// "(sec.usec) CHANNEL ID#DATA" stamped with simulated time (channel b2f: bench → firmware,
// f2b: firmware → bench); optionally the same lines stamped with wall time in a second file,
// pcapng with LINKTYPE_CAN_SOCKETCAN (one interface per direction) for Wireshark, and Vector
// ASC (one channel per direction); pcapng and ASC at the run's wall start plus simulated time.
// The candump files are written in whole lines (64 KiB of them at a time), so a run killed
// mid-way leaves a log that reads to its last complete line; the reader skips a last line cut
// short without its newline.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/sim_time.hpp"
#include "firmware_iface/can_frame.hpp"
#include "firmware_iface/direction.hpp"

namespace hil::fwif {

std::string_view channelName(Direction d);  // "b2f" or "f2b"

class AscWriter;
class PcapngWriter;

class FrameLog {
 public:
  struct Paths {
    std::filesystem::path candump;       // required
    std::filesystem::path wall_candump;  // empty: none
    std::filesystem::path pcapng;        // empty: none
    std::filesystem::path asc;           // Vector ASC; empty: none
    std::int64_t start_unix_us = 0;      // wall time of simulated 0: pcapng's and ASC's absolute times
  };
  // Throws std::runtime_error naming the file that cannot be created.
  explicit FrameLog(const Paths& paths);
  ~FrameLog();
  FrameLog(const FrameLog&) = delete;
  FrameLog& operator=(const FrameLog&) = delete;

  void write(SimTime sim, std::int64_t wall_ns, Direction dir, const CanFrame& frame);
  // Pushes everything to the files; false when any write failed (a full disk): the log is short.
  bool flush();
  std::uint64_t frames() const { return frames_; }

 private:
  class LineFile;
  std::unique_ptr<LineFile> sim_, wall_;
  std::unique_ptr<PcapngWriter> pcap_;
  std::unique_ptr<AscWriter> asc_;
  std::int64_t start_unix_us_ = 0;
  std::uint64_t frames_ = 0;
};

struct LoggedFrame {
  SimTime time;  // the log's timestamp, in µs
  std::string channel;
  CanFrame frame;
  int line = 0;
};

// Reads a candump log; throws ConfigError "file:line: reason" on a malformed line (a last line
// without its newline that does not parse is a write cut short, skipped).
std::vector<LoggedFrame> readCandumpLog(const std::filesystem::path& path);

}  // namespace hil::fwif
