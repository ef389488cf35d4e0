#include "firmware/targets/link/link_hal.hpp"

#include <algorithm>

#include "firmware/core/lockstep.hpp"
#include "firmware_iface/posix_io.hpp"

namespace hil::fwlink {

fw::Frame toFirmware(const fwif::CanFrame& f) {
  fw::Frame g;
  g.id = f.id;
  g.extended = f.extended;
  g.len = f.len;
  std::copy_n(f.data.begin(), 8, g.data);
  return g;
}

fwif::CanFrame fromFirmware(const fw::Frame& g) {
  fwif::CanFrame f;
  f.id = g.id;
  f.extended = g.extended;
  f.len = g.len;
  std::copy_n(g.data, 8, f.data.begin());
  return f;
}

LinkHal::LinkHal(fwif::Transport& link, CycleClock clock)
    : link_(link), clock_(clock), start_(std::chrono::steady_clock::now()) {}

std::uint64_t LinkHal::micros() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start_).count());
}

std::uint32_t LinkHal::cycles() {
  if (clock_ == CycleClock::Simulated) return static_cast<std::uint32_t>(sync_us_ * 1000);
  return static_cast<std::uint32_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}

// A link's own wait may round up to the kernel's tick (a socket timeout: 4 ms at HZ=250), which
// a free-running loop waiting for its next cycle would see as jitter: a short wait on a link
// with a descriptor takes what it holds first and waits the rest in a ppoll (µs). Long waits
// (lockstep's poll tick) keep the link's own, one system call.
fwif::Received LinkHal::receiveWithin(std::chrono::microseconds timeout) {
  constexpr std::chrono::microseconds kShort{20000};
  const int fd = link_.readableFd();
  if (fd < 0 || timeout.count() == 0 || timeout >= kShort) return link_.receive(timeout);
  if (fwif::Received r = link_.receive(std::chrono::microseconds(0)); r.status != fwif::IoStatus::Timeout) return r;
  if (fwif::posix::waitFor(fd, false, timeout) == fwif::posix::Wait::Timeout) return {};
  return link_.receive(std::chrono::microseconds(0));
}

bool LinkHal::waitForFrame(std::chrono::microseconds timeout, fwif::IoStatus& status) {
  status = fwif::IoStatus::Ok;
  if (pending_) return true;
  for (;;) {
    const fwif::Received r = receiveWithin(timeout);
    status = r.status;
    if (r.status != fwif::IoStatus::Ok) return false;
    if (r.frame.fd || r.frame.rtr || r.frame.len > 8) {  // a classic-CAN controller never sees these
      ++ignored_;
      timeout = std::chrono::microseconds(0);
      continue;
    }
    pending_ = toFirmware(r.frame);
    return true;
  }
}

bool LinkHal::receive(fw::Frame& out) {
  fwif::IoStatus status;
  if (!pending_ && !waitForFrame(std::chrono::microseconds(0), status)) return false;
  out = *pending_;
  pending_.reset();
  std::uint64_t t = 0;
  if (fw::parseSync(out, t)) sync_us_ = t;
  return true;
}

bool LinkHal::transmit(const fw::Frame& f) {
  if (outbox_.size() >= kOutbox && !flush()) return false;
  outbox_.push_back(fromFirmware(f));
  return true;
}

bool LinkHal::flush() {
  if (outbox_.empty()) return true;
  const bool ok = link_.sendAll(outbox_) == fwif::IoStatus::Ok;
  if (!ok) ++flush_failures_;
  outbox_.clear();
  return ok;
}

}  // namespace hil::fwlink
