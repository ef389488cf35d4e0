#pragma once
// slcan:///dev/ttyACM0?baud=921600&bitrate=1000000 — CAN over a serial line in the SLCAN
// protocol. As the host (default) it opens the channel like slcand (C, Sn, O) and ignores the
// adapter's acknowledgements; as the device (role=device) it plays the adapter, answering a
// host's commands — which is what the firmware's USART does in QEMU, and what python-can's
// slcan interface expects at the other end of a pty.

#include <chrono>
#include <deque>
#include <string>

#include "firmware_iface/link_url.hpp"
#include "firmware_iface/slcan.hpp"
#include "firmware_iface/transport.hpp"

namespace hil::fwif {

class SlcanTransport final : public Transport {
 public:
  enum class Role : std::uint8_t { Host, Device };
  // Throws TransportError when the device cannot be opened, ConfigError for bad options.
  explicit SlcanTransport(const LinkUrl& url);
  // Over an already open descriptor (a pty master, say), which it takes over.
  SlcanTransport(int fd, Role role, std::string url);
  ~SlcanTransport() override;
  SlcanTransport(const SlcanTransport&) = delete;
  SlcanTransport& operator=(const SlcanTransport&) = delete;

  IoStatus send(const CanFrame& frame) override;
  IoStatus sendAll(std::span<const CanFrame> frames) override;
  Received receive(std::chrono::microseconds timeout) override;
  const std::string& url() const override { return url_; }
  const TransportStats& stats() const override { return stats_; }
  bool channelOpen() const { return open_; }

 private:
  IoStatus writeAll(const std::string& bytes);
  void handle(const SlcanLine& line);
  void answer(const std::string& command);

  int fd_;
  std::string url_;
  Role role_;
  bool open_;  // the CAN channel (O … C), as the device sees it
  bool is_socket_ = false;  // a socket (QEMU's chardev) takes send(MSG_NOSIGNAL), a tty write()
  int opening_replies_ = 0;  // host: replies to C, Sn, O still expected
  std::chrono::milliseconds write_timeout_;
  SlcanReader reader_;
  std::vector<SlcanLine> lines_;
  std::deque<CanFrame> frames_;
  TransportStats stats_;
};

}  // namespace hil::fwif
