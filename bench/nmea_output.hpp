#pragma once
// GNSS as NMEA 0183 on a serial port, beside the CAN link or instead of it: many STM32 robots
// read their GNSS module on a UART. The writer sits at the to-firmware boundary after the
// scenario's faults: it hears each GNSS_STATUS and GNSS_FIX as a plant step publishes them
// (a dropout sends nothing, a lost fix says quality 0, a jump moves the position) and writes
// each fix as the configured sentences, through the serial-line interceptors (a `garbage`
// window damages them); NMEA-only, it then takes the two frames off the link. Speed and course
// come from the truth's ground velocity plus the receiver's velocity noise.
// The port is a new pseudo-terminal ("pty": its other side's path is printed) or a device.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench/nmea.hpp"
#include "common/random.hpp"
#include "fault_injection/boundaries.hpp"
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

struct NmeaWriterDef {
  std::vector<NmeaSentence> sentences;  // each fix as these, in this order
  bool only = false;                    // GNSS on NMEA alone: GNSS_STATUS and GNSS_FIX leave the link
  double velocity_noise = 0.0;          // m/s, σ of the east and north velocity each fix reports
};

class NmeaWriter final : public faults::StepInterceptor, public faults::FrameInterceptor {
 public:
  // `lines`: the boundaries whose serial-line interceptors see each sentence; `rng`: the
  // velocity noise's stream. All must outlive the writer.
  NmeaWriter(const fwif::Catalogue& catalogue, NmeaWriterDef def, NmeaPort& port, const faults::Boundaries& lines, Rng rng);
  void afterStep(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events) override;
  void frames(SimTime t, std::vector<fwif::CanFrame>& frames) override;

  std::uint64_t written() const { return written_; }  // sentences
  std::uint64_t dropped() const { return dropped_; }  // sentences the port had no room for
  std::uint64_t damaged() const { return damaged_; }  // sentences a serial-line interceptor changed

 private:
  void write(SimTime t, const fwif::views::GnssFix& fix);

  const fwif::Catalogue& catalogue_;
  NmeaWriterDef def_;
  NmeaPort& port_;
  const faults::Boundaries& lines_;
  Rng rng_;
  Eigen::Vector2d velocity_{0.0, 0.0};               // m/s, the truth's at the last step
  std::optional<fwif::views::GnssStatus> status_;  // the latest, sent just before each fix
  std::uint64_t written_ = 0, dropped_ = 0, damaged_ = 0;
  std::string sentence_, sent_;
};

}  // namespace hil::bench
