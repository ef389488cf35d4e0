#include "firmware_iface/serial_port.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <pty.h>
#include <sys/file.h>
#include <termios.h>
#include <unistd.h>

#include "common/error.hpp"
#include "firmware_iface/transport.hpp"

namespace hil::fwif {

static speed_t speedFor(long baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: return B0;
  }
}

int openSerialPort(const std::string& path, long baud, const std::string& scheme) {
  const std::string name = scheme + "://" + path;
  const speed_t speed = speedFor(baud);
  if (speed == B0) throw ConfigError("link", name + ": unsupported baud rate " + std::to_string(baud));
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw TransportError(name + ": open: " + std::strerror(errno));
  termios t{};
  if (!::isatty(fd) || ::tcgetattr(fd, &t) != 0) {
    ::close(fd);
    throw TransportError(name + ": not a serial device or pty");
  }
  // A second program on the same line (another bench, slcand) would take half of its bytes.
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    throw TransportError(name + (err == EWOULDBLOCK ? ": busy: another process holds it (flock)" : ": flock: " + std::string(std::strerror(err))));
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD | CS8;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    const int err = errno;
    ::close(fd);
    throw TransportError(name + ": tcsetattr: " + std::strerror(err));
  }
  ::tcflush(fd, TCIOFLUSH);
  return fd;
}

PtyPair openPtyPair(const std::string& scheme) {
  PtyPair p;
  char name[256] = {};
  if (::openpty(&p.master, &p.slave, name, nullptr, nullptr) != 0)
    throw TransportError(scheme + ": cannot open a pseudo-terminal: " + std::strerror(errno));
  termios tio{};
  ::tcgetattr(p.slave, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(p.slave, TCSANOW, &tio);
  ::fcntl(p.master, F_SETFL, ::fcntl(p.master, F_GETFL) | O_NONBLOCK);
  ::fcntl(p.master, F_SETFD, FD_CLOEXEC);
  ::fcntl(p.slave, F_SETFD, FD_CLOEXEC);
  p.name = name;
  return p;
}

}  // namespace hil::fwif
