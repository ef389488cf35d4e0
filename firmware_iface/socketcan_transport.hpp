#pragma once
// socketcan://vcan0?fd=1&filter=100:7F0,200:700 — a raw AF_CAN socket on a Linux CAN
// interface: optional CAN FD, acceptance filters (id:mask, hex), kernel receive timestamps,
// error frames counted (not delivered), and the kernel's drop counter (SO_RXQ_OVFL).
// On a kernel without CAN support opening fails with a TransportError that says so.

#include <chrono>
#include <string>

#include "firmware_iface/link_url.hpp"
#include "firmware_iface/transport.hpp"

namespace hil::fwif {

class SocketCanTransport final : public Transport {
 public:
  explicit SocketCanTransport(const LinkUrl& url);
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  IoStatus send(const CanFrame& frame) override;
  Received receive(std::chrono::microseconds timeout) override;
  int readableFd() const override { return fd_; }
  const std::string& url() const override { return url_; }
  const TransportStats& stats() const override { return stats_; }

  // Whether this kernel can open AF_CAN sockets at all (false here: the build VM has no CAN).
  static bool available(std::string* why = nullptr);

 private:
  int fd_;
  std::string url_;
  bool fd_frames_;
  std::chrono::milliseconds write_timeout_;
  TransportStats stats_;
};

}  // namespace hil::fwif
