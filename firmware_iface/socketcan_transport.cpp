#include "firmware_iface/socketcan_transport.hpp"

#include <array>
#include <charconv>
#include <cerrno>
#include <cstring>
#include <vector>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "common/error.hpp"
#include "firmware_iface/kernel_frame.hpp"
#include "firmware_iface/posix_io.hpp"

namespace hil::fwif {

bool SocketCanTransport::available(std::string* why) {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd >= 0) {
    ::close(fd);
    return true;
  }
  if (why) *why = std::string("socket(AF_CAN): ") + std::strerror(errno);
  return false;
}

static std::vector<can_filter> parseFilters(const LinkUrl& url) {
  std::vector<can_filter> out;
  if (!url.query.count("filter")) return out;
  std::string spec = url.query.at("filter");
  std::size_t pos = 0;
  while (pos <= spec.size()) {
    const std::size_t comma = spec.find(',', pos);
    const std::string item = spec.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const std::size_t colon = item.find(':');
    auto hex = [&](const std::string& s) {
      canid_t v = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v, 16);
      if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
        throw ConfigError("link", "'" + url.text + "': filter " + item + " is not hex id:mask");
      return v;
    };
    if (colon == std::string::npos) throw ConfigError("link", "'" + url.text + "': filter " + item + " is not id:mask");
    out.push_back({hex(item.substr(0, colon)), hex(item.substr(colon + 1))});
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

SocketCanTransport::SocketCanTransport(const LinkUrl& url)
    : fd_(-1), url_(url.text), fd_frames_(url.flag("fd")), write_timeout_(1000) {
  url.allowOnly({"fd", "filter", "write_timeout_ms"});
  write_timeout_ = std::chrono::milliseconds(url.number("write_timeout_ms", 1000, 1, 60000));
  const std::vector<can_filter> filters = parseFilters(url);
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const int err = errno;
    throw TransportError(url_ + ": socket(AF_CAN): " + std::strerror(err) +
                         (err == EAFNOSUPPORT ? " (this kernel has no SocketCAN; see scripts/vcan-vm)" : ""));
  }
  auto fail = [&](const std::string& what) {
    const int err = errno;
    posix::closeFd(fd_);
    throw TransportError(url_ + ": " + what + ": " + std::strerror(err));
  };
  ifreq ifr{};
  if (url.target.size() >= IFNAMSIZ) fail("interface name too long");
  std::strncpy(ifr.ifr_name, url.target.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) != 0) fail("no interface " + url.target);
  const int on = 1;
  if (fd_frames_ && ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) fail("CAN FD");
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask);
  if (!filters.empty() &&
      ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                   static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0)
    fail("filters");
  ::setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
  ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) fail("bind");
}

SocketCanTransport::~SocketCanTransport() { posix::closeFd(fd_); }

IoStatus SocketCanTransport::send(const CanFrame& frame) {
  if (frame.fd && !fd_frames_) {
    ++stats_.send_failures;
    return IoStatus::Error;  // the socket was opened without fd=1
  }
  std::array<std::uint8_t, kFdMtu> buf{};
  const std::size_t n = toKernel(frame, buf);
  if (n == 0) {
    ++stats_.send_failures;
    return IoStatus::Error;
  }
  const auto deadline = std::chrono::steady_clock::now() + write_timeout_;
  for (;;) {
    const ssize_t r = ::write(fd_, buf.data(), n);
    if (r == static_cast<ssize_t>(n)) {
      ++stats_.sent;
      return IoStatus::Ok;
    }
    if (r < 0 && errno == EINTR) continue;
    // ENOBUFS: the interface's transmit queue is full; wait for room until the deadline.
    if (r < 0 && (errno == ENOBUFS || errno == EAGAIN)) {
      const auto left = posix::timeLeft(deadline);
      if (left.count() > 0 && posix::waitFor(fd_, true, left) == posix::Wait::Ready) continue;
    }
    ++stats_.send_failures;
    stats_.last_errno = errno;
    return errno == ENOBUFS || errno == EAGAIN ? IoStatus::Timeout : IoStatus::Error;
  }
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"  // the CMSG_* macros
#pragma GCC diagnostic ignored "-Wsign-conversion"
Received SocketCanTransport::receive(std::chrono::microseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = posix::timeLeft(deadline);
    const posix::Wait w = posix::waitFor(fd_, false, left);
    if (w == posix::Wait::Timeout) return {};
    if (w != posix::Wait::Ready) return {IoStatus::Error, {}, 0};
    std::array<std::uint8_t, kFdMtu> buf{};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))];
    iovec iov{buf.data(), buf.size()};
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      stats_.last_errno = errno;
      return {errno == ENETDOWN ? IoStatus::Closed : IoStatus::Error, {}, 0};
    }
    Received r;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level != SOL_SOCKET) continue;
      if (c->cmsg_type == SO_TIMESTAMPNS) {
        timespec ts{};
        std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
        r.timestamp_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
      } else if (c->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t dropped = 0;
        std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
        stats_.dropped = dropped;  // cumulative, from the kernel
      }
    }
    const auto k = fromKernel({buf.data(), static_cast<std::size_t>(n)});
    if (!k || k->error) {
      ++(k ? stats_.error_frames : stats_.protocol_errors);
      if (std::chrono::steady_clock::now() >= deadline) return {};  // a storm of them must not hold us
      continue;
    }
    ++stats_.received;
    r.status = IoStatus::Ok;
    r.frame = k->frame;
    return r;
  }
}
#pragma GCC diagnostic pop

}  // namespace hil::fwif
