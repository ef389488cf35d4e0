#include "bench/taps/nmea_tap.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/serial_port.hpp"

namespace hil::bench {
namespace {

constexpr int kWriteTimeoutMs = 200;  // a reader slower than this loses sentences (counted)

NmeaFix fixFrom(const fwif::views::GnssFix& fix, const std::optional<fwif::views::GnssStatus>& status, SimTime t,
                const Eigen::Vector2d& velocity) {
  NmeaFix f;
  f.t = t;
  f.lat_deg = fix.latitude;
  f.lon_deg = fix.longitude;
  if (status) {
    f.quality = static_cast<int>(status->quality);
    f.satellites = static_cast<int>(status->satellites);
    f.hdop = status->hdop;
    f.height_m = status->height;
  }
  f.speed_mps = velocity.norm();  // world frame: x east, y north
  const double course = std::atan2(velocity.x(), velocity.y()) * 180.0 / std::numbers::pi;
  f.course_deg = course < 0.0 ? course + 360.0 : course;
  return f;
}

}  // namespace

NmeaPort NmeaPort::open(const std::string& port, long baud) {
  if (port != "pty") return NmeaPort(fwif::openSerialPort(port, baud, "nmea"), -1, port);
  fwif::PtyPair pty = fwif::openPtyPair("nmea");
  return NmeaPort(pty.master, pty.slave, pty.name);
}

NmeaPort::NmeaPort(NmeaPort&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      keep_fd_(std::exchange(other.keep_fd_, -1)),
      path_(std::move(other.path_)),
      unread_(other.unread_) {}

NmeaPort::~NmeaPort() {
  if (fd_ >= 0) ::close(fd_);
  if (keep_fd_ >= 0) ::close(keep_fd_);
}

// Waits for room at most timeout_ms in all; a sentence cut short by the timeout is counted as
// lost (its reader sees a line with a bad checksum, as from a real UART that overran). After a
// timeout the port counts as unread and is not waited for again until a sentence goes out whole:
// a pty nobody has opened costs the run one timeout, not one per sentence.
bool NmeaPort::write(const std::string& sentence, int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(unread_ ? 0 : timeout_ms);
  std::size_t done = 0;
  while (done < sentence.size()) {
    const ssize_t n = ::write(fd_, sentence.data() + done, sentence.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    pollfd p{fd_, POLLOUT, 0};
    if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) {
      unread_ = true;
      return false;
    }
  }
  unread_ = false;
  return true;
}

NmeaTap::NmeaTap(const fwif::Catalogue& catalogue, std::vector<NmeaSentence> sentences, NmeaPort& port)
    : catalogue_(catalogue), sentences_(std::move(sentences)), port_(port) {}

void NmeaTap::observe(const Observation& o) {
  for (const fwif::TimedFrame& f : o.to_firmware) {
    fwif::Group group{};
    fwif::GroupValues values;
    if (catalogue_.decode(f.frame, group, values) != fwif::DecodeStatus::Ok) continue;
    if (group == fwif::Group::GnssStatus) status_ = fwif::views::GnssStatus::from(values);
    if (group != fwif::Group::GnssFix) continue;
    const NmeaFix fix = fixFrom(fwif::views::GnssFix::from(values), status_, f.at, o.truth.chassis.velocity);
    for (const NmeaSentence s : sentences_) (port_.write(nmeaSentence(s, fix), kWriteTimeoutMs) ? written_ : dropped_) += 1;
  }
}

}  // namespace hil::bench
