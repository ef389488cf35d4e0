#pragma once
// The firmware core's HAL over one of the bench's links (firmware_iface's Transport): frames in
// and out through the link, time from the host's monotonic clock. The cycle counter (what
// LOOP_TIMING reports) counts either the host's nanoseconds or simulated ones: in lockstep the
// firmware runs in zero simulated time, so a simulated counter reports 0 µs loops and keeps the
// frames identical run to run, where host nanoseconds measure this machine's load too. Used by
// the host process (hil_fw_host) and by the in-process firmware.

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "firmware/core/hal.hpp"
#include "firmware_iface/transport.hpp"

namespace hil::fwlink {

fw::Frame toFirmware(const fwif::CanFrame& f);
fwif::CanFrame fromFirmware(const fw::Frame& f);

enum class CycleClock : std::uint8_t { Host, Simulated };

class LinkHal final : public fw::Hal {
 public:
  explicit LinkHal(fwif::Transport& link, CycleClock clock = CycleClock::Simulated);

  std::uint64_t micros() override;
  bool receive(fw::Frame& out) override;
  // Queues the frame; flush() sends what is queued in one go (unix: one sendmmsg, one wake-up of
  // the bench), as a UART or CAN driver's TX queue would. A full queue flushes first.
  bool transmit(const fw::Frame& f) override;
  // Sends the queued frames; false (and counted) when the link refused them.
  bool flush();
  std::uint64_t flushFailures() const { return flush_failures_; }
  std::uint32_t cycles() override;
  std::uint32_t cyclesPerMicrosecond() override { return 1000; }  // the counter counts ns

  // Blocks up to `timeout` until a frame is waiting (it stays queued for receive()). False on
  // timeout; `status` says why otherwise (Closed: the bench went away).
  bool waitForFrame(std::chrono::microseconds timeout, fwif::IoStatus& status);
  // Frames that are not classic CAN (FD, remote, 29-bit beyond the firmware's reach) dropped.
  std::uint64_t ignored() const { return ignored_; }

 private:
  fwif::Received receiveWithin(std::chrono::microseconds timeout);
  fwif::Transport& link_;
  CycleClock clock_;
  std::uint64_t sync_us_ = 0;  // the latest SYNC's time (simulated cycle clock)
  std::chrono::steady_clock::time_point start_;
  std::optional<fw::Frame> pending_;
  std::uint64_t ignored_ = 0;
  static constexpr std::size_t kOutbox = 64;
  std::vector<fwif::CanFrame> outbox_;
  std::uint64_t flush_failures_ = 0;
};

}  // namespace hil::fwlink
