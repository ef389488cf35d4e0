#include "firmware_iface/slcan_transport.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include "common/error.hpp"
#include "firmware_iface/posix_io.hpp"
#include "firmware_iface/serial_port.hpp"

namespace hil::fwif {

SlcanTransport::SlcanTransport(const LinkUrl& url)
    : fd_(-1), url_(url.text), role_(Role::Host), open_(false), write_timeout_(1000) {
  url.allowOnly({"baud", "bitrate", "role", "write_timeout_ms"});
  const long baud = url.number("baud", 921600, 1200, 4000000);
  const long bitrate = url.number("bitrate", 1000000, 10000, 1000000);
  write_timeout_ = std::chrono::milliseconds(url.number("write_timeout_ms", 1000, 1, 60000));
  const auto role = url.query.count("role") ? url.query.at("role") : std::string("host");
  if (role != "host" && role != "device") throw ConfigError("link", "'" + url.text + "': role must be host or device");
  role_ = role == "device" ? Role::Device : Role::Host;
  const int code = slcanBitrateCode(bitrate);
  if (code < 0) throw ConfigError("link", "'" + url.text + "': SLCAN has no code for bitrate " + std::to_string(bitrate));
  fd_ = openSerialPort(url.target, baud);
  if (role_ == Role::Host) {
    // Close whatever was open, set the bit rate, open: as slcand does. Replies are read later.
    if (writeAll("C\rS" + std::to_string(code) + "\rO\r") != IoStatus::Ok) {
      posix::closeFd(fd_);
      throw TransportError(url.text + ": cannot write to the adapter");
    }
    open_ = true;
    opening_replies_ = 3;  // C may be refused (BELL) by a closed adapter; that is no error
  }
}

SlcanTransport::SlcanTransport(int fd, Role role, std::string url)
    : fd_(fd), url_(std::move(url)), role_(role), open_(role == Role::Host), write_timeout_(1000) {
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);  // every wait has a deadline
  struct stat st {};
  is_socket_ = ::fstat(fd_, &st) == 0 && S_ISSOCK(st.st_mode);
}

SlcanTransport::~SlcanTransport() {
  if (fd_ >= 0 && role_ == Role::Host) writeAll("C\r");
  posix::closeFd(fd_);
}

IoStatus SlcanTransport::writeAll(const std::string& bytes) {
  std::size_t done = 0;
  const auto deadline = std::chrono::steady_clock::now() + write_timeout_;
  while (done < bytes.size()) {
    // A socket (QEMU's USART chardev) whose peer went away must be an error, not a SIGPIPE.
    const ssize_t n = is_socket_ ? ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL)
                                 : ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      stats_.last_errno = errno;
      return errno == EIO ? IoStatus::Closed : IoStatus::Error;
    }
    const auto left = posix::timeLeft(deadline);
    if (left.count() <= 0 || posix::waitFor(fd_, true, left) == posix::Wait::Timeout) return IoStatus::Timeout;
  }
  return IoStatus::Ok;
}

IoStatus SlcanTransport::send(const CanFrame& frame) { return sendAll(std::span(&frame, 1)); }

IoStatus SlcanTransport::sendAll(std::span<const CanFrame> frames) {
  // One write for the batch (a lockstep step's inputs and SYNC): one wake-up of the reader.
  if (fd_ < 0) return IoStatus::Closed;
  std::string bytes;
  for (const CanFrame& f : frames) {
    if (!sendable(f)) {  // nothing of a bad batch goes out
      ++stats_.send_failures;
      return IoStatus::Error;
    }
    bytes += encodeSlcan(f);
  }
  const IoStatus s = writeAll(bytes);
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
  writeAll(reply);
}

void SlcanTransport::handle(const SlcanLine& line) {
  switch (line.kind) {
    case SlcanLine::Kind::Frame:
      if (role_ == Role::Device && !open_) {  // an adapter refuses frames on a closed channel
        ++stats_.protocol_errors;
        writeAll("\a");
        return;
      }
      frames_.push_back(line.frame);
      if (role_ == Role::Device) writeAll(line.frame.extended ? "Z\r" : "z\r");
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

Received SlcanTransport::receive(std::chrono::microseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (!frames_.empty()) {
      Received r{IoStatus::Ok, frames_.front(), posix::realtimeNs()};
      frames_.pop_front();
      ++stats_.received;
      return r;
    }
    if (fd_ < 0) return {IoStatus::Closed, {}, 0};
    const auto left = posix::timeLeft(deadline);
    const posix::Wait w = posix::waitFor(fd_, false, left);
    if (w == posix::Wait::Timeout) return {};
    char buf[4096];
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      lines_.clear();
      reader_.feed({buf, static_cast<std::size_t>(n)}, lines_);
      for (const SlcanLine& l : lines_) handle(l);
      // A stream of garbage must not keep us past the deadline.
      if (frames_.empty() && std::chrono::steady_clock::now() >= deadline) return {};
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    stats_.last_errno = n < 0 ? errno : 0;
    posix::closeFd(fd_);  // EOF, or EIO: the other side of the pty or the adapter is gone
    return {IoStatus::Closed, {}, 0};
  }
}

}  // namespace hil::fwif
