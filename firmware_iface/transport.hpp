#pragma once
// The one small interface every link to a firmware implements: send a frame, receive one with a
// wall-clock deadline, say what it is (its URL) and what it has counted. Run-time failures are
// statuses, never exceptions; opening a link that cannot work throws TransportError (a bad URL
// throws ConfigError). Back-ends: inproc://, unix://, socketcan://, slcan://, cobs:// (openTransport).

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "firmware_iface/can_frame.hpp"

namespace hil::fwif {

enum class IoStatus : std::uint8_t {
  Ok,
  Timeout,  // nothing arrived before the deadline
  Closed,   // the peer went away; the link stays closed
  Error,    // the operating system refused (see TransportStats::last_errno)
};

struct TransportStats {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t send_failures = 0;
  std::uint64_t protocol_errors = 0;  // garbage on the link: bad datagram sizes, malformed lines, bad lengths
  std::uint64_t error_frames = 0;     // CAN error frames reported by the controller (SocketCAN)
  std::uint64_t dropped = 0;          // frames the kernel dropped for a full receive queue (SO_RXQ_OVFL)
  std::uint64_t bytes_sent = 0;       // bytes written to a serial line (slcan, cobs; 0 on other links)
  std::uint64_t bytes_received = 0;   // bytes read from it
  int last_errno = 0;
};

struct Received {
  IoStatus status = IoStatus::Timeout;
  CanFrame frame;
  std::int64_t timestamp_ns = 0;  // receive time on CLOCK_REALTIME (the kernel's, where it gives one)
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual IoStatus send(const CanFrame& frame) = 0;
  // Sends frames in order; a link that can hand them over in one go (unix: sendmmsg) does, so
  // the peer wakes once for them all. A batch with a frame no bus carries sends nothing (Error);
  // otherwise it stops at the first failure.
  virtual IoStatus sendAll(std::span<const CanFrame> frames) {
    for (const CanFrame& f : frames)
      if (!sendable(f)) return send(f);  // refused and counted like a single bad frame
    for (const CanFrame& f : frames)
      if (const IoStatus s = send(f); s != IoStatus::Ok) return s;
    return IoStatus::Ok;
  }
  // Waits at most `timeout` for one frame; zero polls.
  virtual Received receive(std::chrono::microseconds timeout) = 0;
  // A descriptor that polls readable when a frame may have come (receive(0) takes it), for a
  // caller that waits on it beside a timer (real-time pacing); -1: none, wait with receive().
  // Frames the link has already read in a batch do not make it readable: drain receive(0) first.
  virtual int readableFd() const { return -1; }
  virtual const std::string& url() const = 0;
  virtual const TransportStats& stats() const = 0;
};

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InprocHub;

// Opens the client end of a link: "unix:///path" (connect), "socketcan://vcan0",
// "slcan:///dev/ttyACM0?baud=921600", "cobs:///dev/ttyUSB0?baud=921600" or "inproc://name" (through `hub`, see inproc_transport.hpp).
std::unique_ptr<Transport> openTransport(std::string_view url, InprocHub* hub = nullptr);

}  // namespace hil::fwif
