#include "bench/realtime_pacer.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/timerfd.h>
#include <unistd.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bench/checks/check.hpp"
#include "common/error.hpp"

namespace hil::bench {
namespace {

std::int64_t nowNs(clockid_t clock = CLOCK_MONOTONIC) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleepUntilNs(std::int64_t deadline) {
  const timespec ts{static_cast<time_t>(deadline / 1'000'000'000), static_cast<long>(deadline % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

struct Quantiles {
  double p50, p99, max;  // µs
};

// The checks' quantile over one sorted copy; back in whole µs, as recorded.
Quantiles quantilesUs(std::vector<std::int64_t> v) {
  std::sort(v.begin(), v.end());
  const auto us = [&](double q) { return std::round(quantileMs(v, q) * 1e3); };
  return {us(0.5), us(0.99), us(1.0)};
}

}  // namespace

void RealtimeDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(lateness_budget > SimTime::zero(), "lateness_budget", "must be > 0");
  v.check(silence_timeout > SimTime::zero(), "silence_timeout", "must be > 0");
  v.check(time_sync >= SimTime::zero(), "time_sync", "must be >= 0");
  v.check(reset_settle >= SimTime::zero(), "reset_settle", "must be >= 0");
  v.check(priority >= 0 && priority <= 99, "priority", "must be 0 (normal) or a SCHED_FIFO priority 1..99", priority);
}

std::optional<std::string> BenchLateness::during(SimTime a, SimTime b) const {
  // The spans are in time order; the first that ends after a and starts before b overlaps (a, b].
  const auto it = std::lower_bound(spans_.begin(), spans_.end(), a, [](const Span& s, SimTime t) { return s.to <= t; });
  if (it == spans_.end() || it->from > b) return std::nullopt;
  char buf[128];
  std::snprintf(buf, sizeof buf, "the bench was %.3f ms late between %.3f s and %.3f s", it->worst.toSeconds() * 1e3,
                it->from.toSeconds(), it->to.toSeconds());
  return std::string(buf);
}

void BenchLateness::record(SimTime deadline, SimTime lateness, SimTime budget, SimTime settle) {
  if (lateness <= budget) {
    open_ = false;
    return;
  }
  if (!open_) spans_.push_back({deadline, deadline, SimTime::zero()});
  open_ = true;
  Span& s = spans_.back();
  s.to = std::max(s.to, deadline + lateness + settle);
  s.worst = std::max(s.worst, lateness);
}

RealtimePacer::RealtimePacer(const RealtimeDef& def, SimTime step)
    : def_(def), step_(step), timer_fd_(timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC)) {
  if (timer_fd_ < 0) throw std::runtime_error(std::string("timerfd_create: ") + std::strerror(errno));
}

RealtimePacer::~RealtimePacer() {
  ::close(timer_fd_);
  if (!started_) return;
  if (fifo_) {
    sched_param p{};
    p.sched_priority = old_priority_;
    sched_setscheduler(0, old_policy_, &p);
  }
  if (locked_) munlockall();
  prctl(PR_SET_TIMERSLACK, old_slack_ns_);
}

void RealtimePacer::applyScheduling() {
  // A poll or a sleep may end up to the timer slack late (50 µs by default): 1 ns here.
  old_slack_ns_ = static_cast<unsigned long>(prctl(PR_GET_TIMERSLACK));
  prctl(PR_SET_TIMERSLACK, 1UL);
  if (def_.priority > 0) {
    old_policy_ = sched_getscheduler(0);
    sched_param old{};
    sched_getparam(0, &old);
    old_priority_ = old.sched_priority;
    sched_param p{};
    p.sched_priority = def_.priority;
    if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
      fifo_ = true;
      scheduling_ = "SCHED_FIFO " + std::to_string(def_.priority);
    } else {
      scheduling_ = std::string("normal (SCHED_FIFO refused: ") + std::strerror(errno) + "; it needs CAP_SYS_NICE or an rtprio limit)";
      std::fprintf(stderr, "hilbench: realtime.priority %d: %s\n", def_.priority, scheduling_.c_str());
    }
  }
  if (def_.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      locked_ = true;
      scheduling_ += ", memory locked";
    } else {
      scheduling_ += std::string(", memory not locked (mlockall: ") + std::strerror(errno) + ")";
      std::fprintf(stderr, "hilbench: realtime.lock_memory: mlockall refused: %s\n", std::strerror(errno));
    }
  }
}

void RealtimePacer::start(fwif::Transport& link, const fwif::CanFrame* reset) {
  if (started_) return;
  started_ = true;
  applyScheduling();
  if (reset != nullptr && link.send(*reset) == fwif::IoStatus::Ok) {
    reset_ = true;
    for (const std::int64_t until = nowNs() + def_.reset_settle.count() * 1000; nowNs() < until;)
      if (link.receive(std::chrono::microseconds(1000)).status == fwif::IoStatus::Ok) ++before_start_;
  }
  // What the firmware sent before the run (a board's chatter, a process's first cycles) is not
  // the run's: taken off the link, counted, not judged.
  for (fwif::Received r = link.receive(std::chrono::microseconds(0)); r.status == fwif::IoStatus::Ok;
       r = link.receive(std::chrono::microseconds(0)))
    ++before_start_;
  start_ns_ = nowNs();
  realtime_offset_ = nowNs(CLOCK_REALTIME) - start_ns_;
  last_heard_ns_ = start_ns_;
}

SimTime RealtimePacer::sinceStart(std::int64_t mono_ns) const { return SimTime::us((mono_ns - start_ns_) / 1000); }

fwif::IoStatus RealtimePacer::readUntil(SimTime t, fwif::Transport& link, std::vector<fwif::TimedFrame>& out) {
  const std::int64_t deadline = deadlineNs(t);
  if (sent_ns_ != 0) work_us_.push_back((nowNs() - sent_ns_) / 1000);
  const int fd = link.readableFd();
  if (fd >= 0) armTimer(deadline);
  for (;;) {
    // Whatever has come, then a wait for more or for the deadline, whichever is first.
    for (;;) {
      const fwif::Received r = link.receive(std::chrono::microseconds(0));
      if (r.status == fwif::IoStatus::Timeout) break;
      if (r.status != fwif::IoStatus::Ok) return r.status;
      take(r, out);
    }
    const std::int64_t now = nowNs();
    if (now >= deadline) return fwif::IoStatus::Ok;
    if (now - last_heard_ns_ > def_.silence_timeout.count() * 1000) return fwif::IoStatus::Timeout;
    if (fd >= 0) {
      // The timer is absolute (TFD_TIMER_ABSTIME): a socket timeout would round to the kernel's tick.
      pollfd p[2] = {{timer_fd_, POLLIN, 0}, {fd, POLLIN, 0}};
      if (::poll(p, 2, -1) < 0 && errno != EINTR) return fwif::IoStatus::Error;
      continue;  // a hang-up shows as Closed from receive()
    }
    const fwif::Received r = link.receive(std::chrono::microseconds((deadline - now + 999) / 1000));
    if (r.status == fwif::IoStatus::Timeout) sleepUntilNs(deadline);  // a wait that rounds early waits out the rest
    else if (r.status == fwif::IoStatus::Ok) take(r, out);
    else return r.status;
  }
}

void RealtimePacer::take(const fwif::Received& r, std::vector<fwif::TimedFrame>& out) {
  const std::int64_t read_ns = nowNs();
  last_heard_ns_ = read_ns;
  // A link's receive stamp is CLOCK_REALTIME (the kernel's on SocketCAN, else the read's).
  const std::int64_t arrived = r.timestamp_ns != 0 ? std::min(read_ns, r.timestamp_ns - realtime_offset_) : read_ns;
  out.push_back({sinceStart(arrived), r.frame});
}

void RealtimePacer::armTimer(std::int64_t deadline_ns) {
  const itimerspec at{{0, 0}, {static_cast<time_t>(deadline_ns / 1'000'000'000), static_cast<long>(deadline_ns % 1'000'000'000)}};
  timerfd_settime(timer_fd_, TFD_TIMER_ABSTIME, &at, nullptr);
}

fwif::IoStatus RealtimePacer::send(SimTime t, fwif::Transport& link, std::span<const fwif::CanFrame> frames) {
  if (!stalled_ && t >= def_.test_stall_at) {
    stalled_ = true;
    sleepUntilNs(nowNs() + def_.test_stall.count() * 1000);
  }
  const fwif::IoStatus s = frames.empty() ? fwif::IoStatus::Ok : link.sendAll(frames);
  sent_ns_ = nowNs();
  const SimTime late = SimTime::us(std::max<std::int64_t>(0, (sent_ns_ - deadlineNs(t)) / 1000));
  step_us_.push_back(late.count());
  frame_us_.insert(frame_us_.end(), frames.size(), late.count());
  late_ += late > def_.lateness_budget ? 1 : 0;
  missed_ += late >= step_ ? 1 : 0;
  lateness_.record(t, late, def_.lateness_budget, step_);
  return s;
}

BenchTiming RealtimePacer::timing() const {
  BenchTiming b;
  b.steps = step_us_.size();
  b.frames = frame_us_.size();
  b.late_steps = late_;
  b.missed = missed_;
  const Quantiles step = quantilesUs(step_us_), frame = quantilesUs(frame_us_), work = quantilesUs(work_us_);
  b.step_p50_us = step.p50;
  b.step_p99_us = step.p99;
  b.step_max_us = step.max;
  b.frame_p50_us = frame.p50;
  b.frame_p99_us = frame.p99;
  b.frame_max_us = frame.max;
  b.work_p50_us = work.p50;
  b.work_p99_us = work.p99;
  b.work_max_us = work.max;
  b.budget = def_.lateness_budget;
  b.scheduling = scheduling_;
  b.before_start = before_start_;
  b.reset_before_start = reset_;
  return b;
}

}  // namespace hil::bench
