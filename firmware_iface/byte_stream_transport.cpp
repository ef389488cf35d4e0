#include "firmware_iface/byte_stream_transport.hpp"

#include <cerrno>

#include <fcntl.h>
#include <unistd.h>

#include "firmware_iface/posix_io.hpp"

namespace hil::fwif {

ByteStreamTransport::~ByteStreamTransport() { posix::closeFd(fd_); }

void ByteStreamTransport::adopt(int fd) {
  fd_ = fd;
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  is_socket_ = posix::isSocket(fd_);
}

void ByteStreamTransport::closeLine() { posix::closeFd(fd_); }

IoStatus ByteStreamTransport::writeBytes(std::string_view bytes) {
  if (fd_ < 0) return IoStatus::Closed;
  const IoStatus s = posix::writeAll(fd_, is_socket_, bytes, write_timeout_, stats_.last_errno);
  if (s == IoStatus::Ok) stats_.bytes_sent += bytes.size();
  return s;
}

Received ByteStreamTransport::receive(std::chrono::microseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (!frames_.empty()) {
      Received r{IoStatus::Ok, frames_.front(), posix::realtimeNs()};
      frames_.pop_front();
      ++stats_.received;
      return r;
    }
    if (fd_ < 0) return {IoStatus::Closed, {}, 0};
    if (posix::waitFor(fd_, false, posix::timeLeft(deadline)) == posix::Wait::Timeout) return {};
    char buf[4096];
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      stats_.bytes_received += static_cast<std::uint64_t>(n);
      consume({buf, static_cast<std::size_t>(n)});
      if (frames_.empty() && std::chrono::steady_clock::now() >= deadline) return {};  // garbage keeps no one
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    stats_.last_errno = n < 0 ? errno : 0;
    posix::closeFd(fd_);  // EOF, or EIO: the other side of the pty or the line is gone
    return {IoStatus::Closed, {}, 0};
  }
}

}  // namespace hil::fwif
