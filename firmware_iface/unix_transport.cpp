#include "firmware_iface/unix_transport.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <thread>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include "firmware_iface/kernel_frame.hpp"
#include "firmware_iface/posix_io.hpp"

namespace hil::fwif {

static sockaddr_un address(const std::string& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  if (path.size() >= sizeof a.sun_path) throw TransportError("unix://" + path + ": path longer than " +
                                                             std::to_string(sizeof a.sun_path - 1) + " bytes");
  std::memcpy(a.sun_path, path.c_str(), path.size() + 1);
  return a;
}

static void setSendTimeout(int fd, std::chrono::milliseconds t) {
  timeval tv{static_cast<time_t>(t.count() / 1000), static_cast<suseconds_t>((t.count() % 1000) * 1000)};
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
}

UnixTransport::UnixTransport(int fd, std::string url, std::chrono::milliseconds send_timeout)
    : fd_(fd), url_(std::move(url)) {
  setSendTimeout(fd_, send_timeout);
}

UnixTransport::~UnixTransport() { posix::closeFd(fd_); }

int connectUnix(const std::string& path, int type, std::chrono::milliseconds retry_for) {
  const sockaddr_un a = address(path);
  const auto deadline = std::chrono::steady_clock::now() + retry_for;
  for (;;) {
    // Non-blocking: with the listener's backlog full, a blocking connect would wait for ever.
    const int fd = ::socket(AF_UNIX, type | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) throw TransportError("unix://" + path + ": socket: " + std::strerror(errno));
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0) {
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
      return fd;
    }
    const int err = errno;
    ::close(fd);
    const bool not_yet = err == ENOENT || err == ECONNREFUSED || err == EAGAIN;
    if (!not_yet || std::chrono::steady_clock::now() >= deadline)
      throw TransportError("unix://" + path + ": connect: " + std::strerror(err));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::unique_ptr<UnixTransport> UnixTransport::connect(const std::string& path, std::chrono::milliseconds retry_for,
                                                      std::chrono::milliseconds send_timeout) {
  // Blocking once connected: receives wait under SO_RCVTIMEO.
  return std::make_unique<UnixTransport>(connectUnix(path, SOCK_SEQPACKET, retry_for), "unix://" + path, send_timeout);
}

std::pair<std::unique_ptr<UnixTransport>, std::unique_ptr<UnixTransport>> UnixTransport::pair() {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv) != 0)
    throw TransportError(std::string("unix socketpair: ") + std::strerror(errno));
  return {std::make_unique<UnixTransport>(sv[0], "unix://pair/0", std::chrono::seconds(1)),
          std::make_unique<UnixTransport>(sv[1], "unix://pair/1", std::chrono::seconds(1))};
}

IoStatus UnixTransport::failed(int err) {
  ++stats_.send_failures;
  stats_.last_errno = err;
  if (err == EPIPE || err == ECONNRESET || err == ENOTCONN) return IoStatus::Closed;
  if (err == EAGAIN || err == EWOULDBLOCK) return IoStatus::Timeout;  // the peer stopped reading
  return IoStatus::Error;
}

IoStatus UnixTransport::send(const CanFrame& frame) {
  if (fd_ < 0) return IoStatus::Closed;
  std::array<std::uint8_t, kFdMtu> buf{};
  const std::size_t n = toKernel(frame, buf);
  if (n == 0) return failed(EINVAL);
  for (;;) {
    const ssize_t r = ::send(fd_, buf.data(), n, MSG_NOSIGNAL);
    if (r == static_cast<ssize_t>(n)) {
      ++stats_.sent;
      return IoStatus::Ok;
    }
    if (r < 0 && errno == EINTR) continue;
    return failed(r < 0 ? errno : EIO);
  }
}

IoStatus UnixTransport::sendAll(std::span<const CanFrame> frames) {
  if (fd_ < 0) return IoStatus::Closed;
  constexpr std::size_t kBatch = 64;
  std::array<std::array<std::uint8_t, kFdMtu>, kBatch> bufs;
  std::array<iovec, kBatch> iov;
  std::array<mmsghdr, kBatch> msgs;
  while (!frames.empty()) {
    const std::size_t n = std::min(frames.size(), kBatch);
    for (std::size_t i = 0; i < n; ++i) {
      iov[i] = {bufs[i].data(), toKernel(frames[i], bufs[i])};
      if (iov[i].iov_len == 0) return failed(EINVAL);  // nothing of a bad batch goes out
      msgs[i] = {};
      msgs[i].msg_hdr.msg_iov = &iov[i];
      msgs[i].msg_hdr.msg_iovlen = 1;
    }
    const int sent = ::sendmmsg(fd_, msgs.data(), static_cast<unsigned>(n), MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return failed(sent < 0 ? errno : EIO);
    stats_.sent += static_cast<std::uint64_t>(sent);
    frames = frames.subspan(static_cast<std::size_t>(sent));
  }
  return IoStatus::Ok;
}

bool UnixTransport::armReceiveTimeout(std::chrono::microseconds left) {
  // Blocking recv under SO_RCVTIMEO costs one syscall where poll + recv cost two; the timeout
  // is kept on a 1 ms grid (rounded up) so that it rarely needs setting again.
  const std::int64_t ms = (left.count() + 999) / 1000;
  if (ms == rcv_timeout_ms_) return true;
  const timeval tv{static_cast<time_t>(ms / 1000), static_cast<suseconds_t>((ms % 1000) * 1000)};
  if (setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) return false;
  rcv_timeout_ms_ = ms;
  return true;
}

Received UnixTransport::receive(std::chrono::microseconds timeout) {
  if (rx_next_ < rx_.size()) return {IoStatus::Ok, rx_[rx_next_++], rx_time_ns_};
  if (rx_closed_ || fd_ < 0) return {IoStatus::Closed, {}, 0};
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const auto spin_until = std::chrono::steady_clock::now() + std::min(spin_, timeout);
  for (bool first = true;; first = false) {
    const auto now = std::chrono::steady_clock::now();
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - now);
    const bool spinning = now < spin_until;
    const bool poll_only = left.count() <= 0 || spinning;
    if (left.count() <= 0 && !first) return {};
    if (!poll_only && !armReceiveTimeout(left)) {
      stats_.last_errno = errno;
      return {IoStatus::Error, {}, 0};
    }
    const int n = receiveBatch(poll_only);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        if (spinning) continue;
        if (poll_only || std::chrono::steady_clock::now() >= deadline) return {};
        continue;
      }
      if (errno == EINTR) continue;
      stats_.last_errno = errno;
      return {errno == ECONNRESET ? IoStatus::Closed : IoStatus::Error, {}, 0};
    }
    if (rx_next_ < rx_.size()) return {IoStatus::Ok, rx_[rx_next_++], rx_time_ns_};
    if (rx_closed_) return {IoStatus::Closed, {}, 0};
    // Only garbage came: counted, and the wait goes on.
  }
}

int UnixTransport::receiveBatch(bool poll_only) {
  // One recvmmsg takes every datagram waiting (up to kRxBatch): after the first, which may
  // block under SO_RCVTIMEO, MSG_WAITFORONE takes only what is already there.
  std::array<iovec, kRxBatch> iov;
  std::array<mmsghdr, kRxBatch> msgs;
  for (std::size_t i = 0; i < kRxBatch; ++i) {
    iov[i] = {rx_bufs_[i].data(), rx_bufs_[i].size()};
    msgs[i] = {};
    msgs[i].msg_hdr.msg_iov = &iov[i];
    msgs[i].msg_hdr.msg_iovlen = 1;
  }
  const int flags = MSG_TRUNC | MSG_WAITFORONE | (poll_only ? MSG_DONTWAIT : 0);
  const int n = ::recvmmsg(fd_, msgs.data(), static_cast<unsigned>(kRxBatch), flags, nullptr);
  if (n <= 0) return n;
  rx_.clear();
  rx_next_ = 0;
  rx_time_ns_ = posix::realtimeNs();
  for (int i = 0; i < n; ++i) {
    const std::size_t size = msgs[static_cast<std::size_t>(i)].msg_len;
    if (size == 0) {  // the peer shut the connection: what came before it is still delivered
      rx_closed_ = true;
      break;
    }
    const auto& buf = rx_bufs_[static_cast<std::size_t>(i)];
    const auto k = size <= buf.size() ? fromKernel({buf.data(), size}) : std::nullopt;
    if (!k || k->error) {
      ++stats_.protocol_errors;  // not a frame: counted and skipped
      continue;
    }
    ++stats_.received;
    rx_.push_back(k->frame);
  }
  return n;
}

// A socket file left by a bench that died is removed; anything else at the path (a file, a
// directory, a live listener) is an error, never deleted.
static void removeStaleSocket(const std::string& path, const sockaddr_un& a) {
  struct stat st{};
  if (::lstat(path.c_str(), &st) != 0) return;  // nothing there
  if (!S_ISSOCK(st.st_mode)) throw TransportError("unix://" + path + ": exists and is not a socket");
  const int probe = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  const bool live = probe >= 0 && ::connect(probe, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  const int err = errno;
  if (probe >= 0) ::close(probe);
  if (live || (err != ECONNREFUSED && err != ENOENT)) throw TransportError("unix://" + path + ": in use by a running bench");
  ::unlink(path.c_str());
}

UnixListener::UnixListener(std::string path) : path_(std::move(path)), fd_(-1) {
  const sockaddr_un a = address(path_);
  removeStaleSocket(path_, a);
  fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw TransportError(url() + ": socket: " + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 1) != 0) {
    const int err = errno;
    posix::closeFd(fd_);
    throw TransportError(url() + ": bind/listen: " + std::strerror(err));
  }
}

UnixListener::~UnixListener() {
  if (fd_ >= 0) ::unlink(path_.c_str());  // ours: we bound it
  posix::closeFd(fd_);
}

std::unique_ptr<UnixTransport> UnixListener::accept(std::chrono::milliseconds timeout) {
  if (posix::waitFor(fd_, false, timeout) != posix::Wait::Ready) return nullptr;
  const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return nullptr;
  return std::make_unique<UnixTransport>(fd, url(), std::chrono::seconds(1));
}

}  // namespace hil::fwif
