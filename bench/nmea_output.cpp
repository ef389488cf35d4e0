#include "bench/nmea_output.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>

#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/posix_io.hpp"
#include "firmware_iface/serial_port.hpp"

namespace hil::bench {
namespace {

constexpr int kWriteTimeoutMs = 200;  // a reader slower than this loses sentences (counted)

NmeaFix fixFrom(const fwif::views::GnssFix& fix, const std::optional<fwif::views::GnssStatus>& status, SimTime t,
                const Eigen::Vector2d& velocity) {  // m/s, east and north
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
  int last_errno = 0;
  const fwif::IoStatus s = fwif::posix::writeAll(fd_, false, sentence, std::chrono::milliseconds(unread_ ? 0 : timeout_ms), last_errno);
  unread_ = s == fwif::IoStatus::Timeout;
  return s == fwif::IoStatus::Ok;
}

NmeaWriter::NmeaWriter(const fwif::Catalogue& catalogue, NmeaWriterDef def, NmeaPort& port, const faults::Boundaries& lines, Rng rng)
    : catalogue_(catalogue), def_(std::move(def)), port_(port), lines_(lines), rng_(rng) {}

void NmeaWriter::afterStep(SimTime, const plant::Truth& truth, std::span<const plant::PlantEvent>) {
  velocity_ = truth.chassis.velocity;
}

void NmeaWriter::frames(SimTime t, std::vector<fwif::CanFrame>& frames) {
  std::erase_if(frames, [&](const fwif::CanFrame& f) {
    fwif::Group group{};
    fwif::GroupValues values;
    if (catalogue_.decode(f, group, values) != fwif::DecodeStatus::Ok) return false;
    if (group == fwif::Group::GnssStatus) status_ = fwif::views::GnssStatus::from(values);
    else if (group == fwif::Group::GnssFix) write(t, fwif::views::GnssFix::from(values));
    else return false;
    return def_.only;
  });
}

void NmeaWriter::write(SimTime t, const fwif::views::GnssFix& fix) {
  // Drawn for every fix, also at zero noise: the stream's order never depends on the budget.
  const Eigen::Vector2d noise{rng_.normal(), rng_.normal()};
  const NmeaFix f = fixFrom(fix, status_, t, velocity_ + def_.velocity_noise * noise);
  for (const NmeaSentence s : def_.sentences) {
    sentence_ = nmeaSentence(s, f);
    sent_ = sentence_;
    lines_.serialLine(t, sent_);
    damaged_ += sent_ != sentence_ ? 1 : 0;
    (port_.write(sent_, kWriteTimeoutMs) ? written_ : dropped_) += 1;
  }
}

}  // namespace hil::bench
