#pragma once
// unix:///path — a SOCK_SEQPACKET Unix socket, each datagram one frame in SocketCAN's own
// can_frame/canfd_frame layout: SocketCAN semantics on hosts whose kernel has no CAN. The bench
// listens (UnixListener), the firmware connects (openTransport / UnixTransport::connect).

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>
#include <string>
#include <utility>

#include "firmware_iface/kernel_frame.hpp"
#include "firmware_iface/transport.hpp"

namespace hil::fwif {

class UnixTransport final : public Transport {
 public:
  // Takes ownership of a connected SOCK_SEQPACKET socket.
  UnixTransport(int fd, std::string url, std::chrono::milliseconds send_timeout);
  ~UnixTransport() override;
  UnixTransport(const UnixTransport&) = delete;
  UnixTransport& operator=(const UnixTransport&) = delete;

  // Connects to a listening bench, retrying while the socket file does not exist yet for up to
  // `retry_for`. Throws TransportError when it cannot.
  static std::unique_ptr<UnixTransport> connect(const std::string& path, std::chrono::milliseconds retry_for,
                                                std::chrono::milliseconds send_timeout = std::chrono::seconds(1));
  // Two connected ends (socketpair), for tests and for handing one end to a child process.
  static std::pair<std::unique_ptr<UnixTransport>, std::unique_ptr<UnixTransport>> pair();

  IoStatus send(const CanFrame& frame) override;
  IoStatus sendAll(std::span<const CanFrame> frames) override;
  Received receive(std::chrono::microseconds timeout) override;
  int readableFd() const override { return fd_; }
  const std::string& url() const override { return url_; }
  const TransportStats& stats() const override { return stats_; }
  int fd() const { return fd_; }
  // Before blocking, poll for up to `spin` without sleeping. In lockstep the answer usually comes
  // within microseconds, and a sleeping thread takes ~10 µs to wake on a VM; spinning trades CPU
  // for that latency (off by default; unix:///path?spin_us=50).
  void setSpin(std::chrono::microseconds spin) { spin_ = spin; }

 private:
  static constexpr std::size_t kRxBatch = 32;
  bool armReceiveTimeout(std::chrono::microseconds left);
  int receiveBatch(bool poll_only);  // recvmmsg into rx_: datagrams read, or −1 with errno
  IoStatus failed(int err);  // counts a failed send and maps errno to a status

  int fd_;
  std::string url_;
  TransportStats stats_;
  std::int64_t rcv_timeout_ms_ = -1;  // SO_RCVTIMEO as last set
  std::chrono::microseconds spin_{0};
  // Frames read in one recvmmsg and not yet handed out (in order), and when they were read.
  std::array<std::array<std::uint8_t, kFdMtu + 1>, kRxBatch> rx_bufs_{};  // + 1: an oversized datagram shows
  std::vector<CanFrame> rx_;
  std::size_t rx_next_ = 0;
  std::int64_t rx_time_ns_ = 0;
  bool rx_closed_ = false;  // the peer's shutdown came in a batch, after the frames before it
};

// A connected AF_UNIX socket of `type` (SOCK_SEQPACKET, SOCK_STREAM) at `path`, blocking, retrying
// while nothing listens there yet for up to `retry_for`. Throws TransportError naming the path.
int connectUnix(const std::string& path, int type, std::chrono::milliseconds retry_for);

class UnixListener {
 public:
  // Binds and listens at `path`, replacing a stale socket file. Throws TransportError.
  explicit UnixListener(std::string path);
  ~UnixListener();
  UnixListener(const UnixListener&) = delete;
  UnixListener& operator=(const UnixListener&) = delete;

  // The connection of the first peer within `timeout`, or nullptr.
  std::unique_ptr<UnixTransport> accept(std::chrono::milliseconds timeout);
  std::string url() const { return "unix://" + path_; }

 private:
  std::string path_;
  int fd_;
};

}  // namespace hil::fwif
