#include "firmware_iface/cobs_transport.hpp"

#include "firmware_iface/serial_port.hpp"

namespace hil::fwif {

CobsTransport::CobsTransport(const LinkUrl& url) : ByteStreamTransport(url.text) {
  url.allowOnly({"baud", "write_timeout_ms"});
  const long baud = url.number("baud", 921600, 1200, 4000000);
  write_timeout_ = std::chrono::milliseconds(url.number("write_timeout_ms", 1000, 1, 60000));
  adopt(openSerialPort(url.target, baud, "cobs"));
}

CobsTransport::CobsTransport(int fd, std::string url) : ByteStreamTransport(std::move(url)) { adopt(fd); }

IoStatus CobsTransport::sendAll(std::span<const CanFrame> frames) {
  if (!isOpen()) return IoStatus::Closed;
  for (const CanFrame& f : frames) {
    if (!sendable(f)) {  // nothing of a bad batch goes out
      ++stats_.send_failures;
      return IoStatus::Error;
    }
  }
  std::string bytes(started_ ? 0 : 1, '\0');
  encodeCobsPackets(frames, bytes);
  const IoStatus s = writeBytes(bytes);
  if (s != IoStatus::Ok) {
    ++stats_.send_failures;
    return s;
  }
  started_ = true;
  stats_.sent += frames.size();
  return s;
}

void CobsTransport::consume(std::string_view bytes) {
  decoded_.clear();
  stats_.protocol_errors += reader_.feed(bytes, decoded_).bad_packets;
  for (const CanFrame& f : decoded_) deliver(f);
}

}  // namespace hil::fwif
