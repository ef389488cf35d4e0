#pragma once
// slcan:///dev/ttyACM0?baud=921600&bitrate=1000000 — CAN over a serial line in the SLCAN
// protocol. As the host (default) it opens the channel like slcand (C, Sn, O) and ignores the
// adapter's acknowledgements; as the device (role=device) it plays the adapter, answering a
// host's commands — which is what the firmware's USART does in QEMU, and what python-can's
// slcan interface expects at the other end of a pty.

#include <string>
#include <vector>

#include "firmware_iface/byte_stream_transport.hpp"
#include "firmware_iface/link_url.hpp"
#include "firmware_iface/slcan.hpp"

namespace hil::fwif {

class SlcanTransport final : public ByteStreamTransport {
 public:
  enum class Role : std::uint8_t { Host, Device };
  // Throws TransportError when the device cannot be opened, ConfigError for bad options.
  explicit SlcanTransport(const LinkUrl& url);
  // Over an already open descriptor (a pty master, say), which it takes over.
  SlcanTransport(int fd, Role role, std::string url);
  ~SlcanTransport() override;

  IoStatus send(const CanFrame& frame) override;
  IoStatus sendAll(std::span<const CanFrame> frames) override;
  bool channelOpen() const { return open_; }
  // Host over a descriptor: opens the device's channel at `bitrate` (C, Sn, O, as slcand does);
  // the replies are read with the frames. Not an adapter that is already open (QEMU's USART).
  IoStatus openChannel(long bitrate = 1000000);
  // The device has answered every command of the last opening (read with the frames).
  bool openingAnswered() const { return opening_replies_ == 0; }

 private:
  void consume(std::string_view bytes) override;
  void handle(const SlcanLine& line);
  void answer(const std::string& command);

  Role role_;
  bool open_;  // the CAN channel (O … C), as the device sees it
  int opening_replies_ = 0;  // host: replies to C, Sn, O still expected
  SlcanReader reader_;
  std::vector<SlcanLine> lines_;
};

}  // namespace hil::fwif
