#pragma once
// GNSS as NMEA 0183 on a serial port, beside the CAN link: many STM32 robots read their GNSS
// module on a UART. The tap listens to the GNSS_STATUS and GNSS_FIX frames sent to the firmware,
// after the faults acted on them (a dropout sends nothing, a lost fix says quality 0, a jump
// moves the position), and writes each fix as the configured sentences, in publish order. Speed
// and course come from the truth's ground velocity (the GNSS model has no velocity noise).
// The port is a new pseudo-terminal ("pty": its other side's path is printed) or a device.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench/nmea.hpp"
#include "bench/tap.hpp"
#include "firmware_iface/bench_groups_views.hpp"

namespace hil::fwif {
class Catalogue;
}

namespace hil::bench {

// An open NMEA output. Owns its descriptors; not copyable.
class NmeaPort {
 public:
  // "pty": a new pseudo-terminal in raw mode; else a serial device at `baud`. Throws
  // std::runtime_error naming the port and the reason.
  static NmeaPort open(const std::string& port, long baud);
  NmeaPort(NmeaPort&& other) noexcept;
  NmeaPort& operator=(NmeaPort&&) = delete;
  ~NmeaPort();

  const std::string& path() const { return path_; }  // what a reader opens
  // Writes one sentence within `timeout_ms` of waiting for room (none while the port is unread);
  // false when it could not.
  bool write(const std::string& sentence, int timeout_ms);

 private:
  NmeaPort(int fd, int keep_fd, std::string path) : fd_(fd), keep_fd_(keep_fd), path_(std::move(path)) {}
  int fd_ = -1;       // written
  int keep_fd_ = -1;  // a pty's other side, held open so sentences wait for a late reader
  std::string path_;
  bool unread_ = false;  // the last write timed out: nobody is reading
};

class NmeaTap final : public StopTap {
 public:
  NmeaTap(const fwif::Catalogue& catalogue, std::vector<NmeaSentence> sentences, NmeaPort& port);
  void observe(const Observation& o) override;

  std::uint64_t written() const { return written_; }  // sentences
  std::uint64_t dropped() const { return dropped_; }  // sentences the port had no room for

 private:
  const fwif::Catalogue& catalogue_;
  std::vector<NmeaSentence> sentences_;
  NmeaPort& port_;
  std::optional<fwif::views::GnssStatus> status_;  // the latest, sent just before each fix
  std::uint64_t written_ = 0, dropped_ = 0;
};

}  // namespace hil::bench
