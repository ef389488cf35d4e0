#pragma once
// What the serial-line transports (slcan://, cobs://) share: a non-blocking descriptor — a tty,
// a pty, or QEMU's USART socket — written within a timeout, read until a deadline, its bytes
// counted; each framing only turns received bytes into frames (consume) and frames into bytes.

#include <chrono>
#include <deque>
#include <string>
#include <string_view>

#include "firmware_iface/transport.hpp"

namespace hil::fwif {

class ByteStreamTransport : public Transport {
 public:
  ~ByteStreamTransport() override;  // closes the descriptor
  ByteStreamTransport(const ByteStreamTransport&) = delete;
  ByteStreamTransport& operator=(const ByteStreamTransport&) = delete;

  Received receive(std::chrono::microseconds timeout) final;
  int readableFd() const final { return fd_; }
  const std::string& url() const final { return url_; }
  const TransportStats& stats() const final { return stats_; }

 protected:
  explicit ByteStreamTransport(std::string url) : url_(std::move(url)) {}
  // Takes over an open descriptor (made non-blocking: every wait has a deadline).
  void adopt(int fd);
  bool isOpen() const { return fd_ >= 0; }
  void closeLine();
  // Writes all of `bytes` within the write timeout; counts them once written.
  IoStatus writeBytes(std::string_view bytes);
  // Received bytes, in order: the framing's parser; frames it finds go to deliver().
  virtual void consume(std::string_view bytes) = 0;
  void deliver(const CanFrame& f) { frames_.push_back(f); }

  std::chrono::milliseconds write_timeout_{1000};
  TransportStats stats_;

 private:
  int fd_ = -1;
  std::string url_;
  bool is_socket_ = false;  // a socket (QEMU's chardev) takes send(MSG_NOSIGNAL), a tty write()
  std::deque<CanFrame> frames_;
};

}  // namespace hil::fwif
