#pragma once
// cobs:///dev/ttyUSB0?baud=921600 — CAN frames on a serial line in the compact binary framing
// (cobs_frames.hpp, docs/link_framing.md): about half SLCAN's bytes, each packet checked by a
// CRC-16. Symmetric: both ends speak alike, there is no adapter to open. A batch (sendAll) goes
// as few packets as fit 254 bytes, so the peer decodes a lockstep step's inputs from one packet.
// The stream starts with a 0 byte, which ends whatever the peer had half-received.

#include <string>
#include <vector>

#include "firmware_iface/byte_stream_transport.hpp"
#include "firmware_iface/cobs_frames.hpp"
#include "firmware_iface/link_url.hpp"

namespace hil::fwif {

class CobsTransport final : public ByteStreamTransport {
 public:
  // Throws TransportError when the device cannot be opened, ConfigError for bad options.
  explicit CobsTransport(const LinkUrl& url);
  // Over an already open descriptor (a pty master, QEMU's USART socket), which it takes over.
  CobsTransport(int fd, std::string url);

  IoStatus send(const CanFrame& frame) override { return sendAll(std::span(&frame, 1)); }
  IoStatus sendAll(std::span<const CanFrame> frames) override;

 private:
  void consume(std::string_view bytes) override;

  bool started_ = false;  // the leading 0 has gone out
  CobsReader reader_;
  std::vector<CanFrame> decoded_;
};

}  // namespace hil::fwif
