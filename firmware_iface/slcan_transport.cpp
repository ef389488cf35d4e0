#include "firmware_iface/slcan_transport.hpp"

#include "common/error.hpp"
#include "firmware_iface/serial_port.hpp"

namespace hil::fwif {

SlcanTransport::SlcanTransport(const LinkUrl& url) : ByteStreamTransport(url.text), role_(Role::Host), open_(false) {
  url.allowOnly({"baud", "bitrate", "role", "write_timeout_ms"});
  const long baud = url.number("baud", 921600, 1200, 4000000);
  const long bitrate = url.number("bitrate", 1000000, 10000, 1000000);
  write_timeout_ = std::chrono::milliseconds(url.number("write_timeout_ms", 1000, 1, 60000));
  const auto role = url.query.count("role") ? url.query.at("role") : std::string("host");
  if (role != "host" && role != "device") throw ConfigError("link", "'" + url.text + "': role must be host or device");
  role_ = role == "device" ? Role::Device : Role::Host;
  const int code = slcanBitrateCode(bitrate);
  if (code < 0) throw ConfigError("link", "'" + url.text + "': SLCAN has no code for bitrate " + std::to_string(bitrate));
  adopt(openSerialPort(url.target, baud, "slcan"));
  if (role_ == Role::Host && openChannel(bitrate) != IoStatus::Ok) {
    closeLine();
    throw TransportError(url.text + ": cannot write to the adapter");
  }
}

IoStatus SlcanTransport::openChannel(long bitrate) {
  // Close whatever was open, set the bit rate, open: as slcand does. Replies are read later.
  const IoStatus s = writeBytes("C\rS" + std::to_string(slcanBitrateCode(bitrate)) + "\rO\r");
  if (s != IoStatus::Ok) return s;
  open_ = true;
  opening_replies_ = 3;  // C may be refused (BELL) by a closed adapter; that is no error
  return s;
}

SlcanTransport::SlcanTransport(int fd, Role role, std::string url)
    : ByteStreamTransport(std::move(url)), role_(role), open_(role == Role::Host) {
  adopt(fd);
}

SlcanTransport::~SlcanTransport() {
  if (isOpen() && role_ == Role::Host) writeBytes("C\r");  // the descriptor closes in the base
}

IoStatus SlcanTransport::send(const CanFrame& frame) { return sendAll(std::span(&frame, 1)); }

IoStatus SlcanTransport::sendAll(std::span<const CanFrame> frames) {
  // One write for the batch (a lockstep step's inputs and SYNC): one wake-up of the reader.
  if (!isOpen()) return IoStatus::Closed;
  std::string bytes;
  for (const CanFrame& f : frames) {
    if (!sendable(f)) {  // nothing of a bad batch goes out
      ++stats_.send_failures;
      return IoStatus::Error;
    }
    bytes += encodeSlcan(f);
  }
  const IoStatus s = writeBytes(bytes);
  if (s == IoStatus::Ok) stats_.sent += frames.size();
  else ++stats_.send_failures;
  return s;
}

void SlcanTransport::answer(const std::string& c) {
  const char k = c[0];
  std::string reply = "\r";
  if (k == 'O' || k == 'L') open_ = true;
  else if (k == 'C') open_ = false;
  else if (k == 'V') reply = "V1013\r";
  else if (k == 'v') reply = "vHIL1\r";
  else if (k == 'N') reply = "NHIL0\r";
  else if (k == 'F') reply = "F00\r";
  else if (k == 'S' && (c.size() != 2 || c[1] < '0' || c[1] > '8')) reply = "\a";
  else if (k != 'S' && k != 's' && k != 'Z' && k != 'M' && k != 'm' && k != 'X' && k != 'Q') reply = "\a";
  if (reply == "\a") ++stats_.protocol_errors;
  writeBytes(reply);
}

void SlcanTransport::handle(const SlcanLine& line) {
  switch (line.kind) {
    case SlcanLine::Kind::Frame:
      if (role_ == Role::Device && !open_) {  // an adapter refuses frames on a closed channel
        ++stats_.protocol_errors;
        writeBytes("\a");
        return;
      }
      deliver(line.frame);
      if (role_ == Role::Device) writeBytes(line.frame.extended ? "Z\r" : "z\r");
      return;
    case SlcanLine::Kind::Command:
      if (role_ == Role::Device) answer(line.text);
      else if (line.text != "z" && line.text != "Z") ++stats_.protocol_errors;  // z/Z: transmit acks
      return;
    case SlcanLine::Kind::Ok:
      if (opening_replies_ > 0) --opening_replies_;
      return;
    case SlcanLine::Kind::Bell:
      if (opening_replies_ > 0) {
        --opening_replies_;
      } else if (role_ == Role::Host) {
        ++stats_.send_failures;  // the adapter refused a frame (its transmit FIFO was full)
      } else {
        ++stats_.protocol_errors;
      }
      return;
    case SlcanLine::Kind::Bad:
      ++stats_.protocol_errors;
      return;
  }
}

void SlcanTransport::consume(std::string_view bytes) {
  lines_.clear();
  reader_.feed(bytes, lines_);
  for (const SlcanLine& l : lines_) handle(l);
}

}  // namespace hil::fwif
