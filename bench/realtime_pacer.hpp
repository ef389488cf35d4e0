#pragma once
// Real-time pacing, for a firmware that keeps its own time (a board, `hil_fw_host
// --free-running`): plant step k belongs to the wall-clock instant start + k·step on
// CLOCK_MONOTONIC, an absolute deadline (never an accumulated sleep). Until a step's deadline
// the pacer reads the firmware's frames, each stamped with its arrival on the run's timeline
// (the kernel's receive time where the link gives one, else the read time); at the deadline the
// step's sensor frames go out. Every step's lateness (frames out − deadline) is recorded, and
// the spans where it passed the budget are what a timing check asks about before it blames
// the firmware (Observation::bench). A bench that falls behind catches up on the same deadlines.

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/sim_time.hpp"
#include "firmware_iface/lockstep.hpp"
#include "firmware_iface/transport.hpp"

namespace hil::bench {

// A scenario's `realtime:` keys (used with `timing: realtime`).
struct RealtimeDef {
  SimTime lateness_budget = SimTime::us(500);  // the bench's own lateness beyond which timing checks are inconclusive
  SimTime silence_timeout = SimTime::s(1);     // no frame from the firmware for this long (wall clock): hang
  int priority = 0;                            // SCHED_FIFO priority (1..99) where permitted; 0: normal scheduling
  bool lock_memory = false;                    // mlockall, so no page fault stalls a step
  bool reset_at_start = true;                  // BENCH_CONTROL Reset before t = 0: the firmware boots with the run
  SimTime reset_settle = SimTime::ms(200);     // after that reset, how long the bench waits (not judged) before t = 0
  SimTime time_sync = SimTime::s(1);           // a TIME_MARK with the bench's time at t = 0 and this often (0: only at 0)
  // Test-only (hilbench run --test-bench-stall): the bench sleeps `test_stall` at its stop for this time.
  SimTime test_stall_at = SimTime::max();
  SimTime test_stall = SimTime::zero();

  template <class A>
  void describe(A& a) {
    a.field("lateness_budget", lateness_budget, "", "the bench's own lateness beyond which a timing check says inconclusive");
    a.field("silence_timeout", silence_timeout, "", "no frame from the firmware for this long: the verdict is hang");
    a.field("priority", priority, "", "SCHED_FIFO priority 1..99 where permitted (a message when not); 0: normal scheduling");
    a.field("lock_memory", lock_memory, "", "mlockall before the run, where permitted");
    a.field("reset_at_start", reset_at_start, "",
            "send BENCH_CONTROL Reset before t = 0: a board (or a process) that booted before the run boots again with its sensors");
    a.field("reset_settle", reset_settle, "", "after that reset, the wait before t = 0 (the reboot's frames are counted, not judged)");
    a.field("time_sync", time_sync, "",
            "a TIME_MARK with the bench's time at t = 0 and this often (0 s: at 0 only): a board maps the bench's timestamps (exposure) to its clock");
  }
  void validate(const std::string& at) const;  // throws ConfigError
};

// The spans of the run's timeline where the bench was later than its budget.
class BenchLateness {
 public:
  struct Span {
    SimTime from, to;  // first late deadline .. a step after the bench caught up (frames queued meanwhile are read by then)
    SimTime worst;     // the largest lateness in it
  };
  BenchLateness() = default;
  explicit BenchLateness(std::vector<Span> spans) : spans_(std::move(spans)) {}  // as recorded (an offline re-check)
  // Why (a, b] cannot be trusted to the firmware ("the bench was 31.2 ms late at 5.001 s"), or
  // nullopt: the bench kept its budget there.
  std::optional<std::string> during(SimTime a, SimTime b) const;
  const std::vector<Span>& spans() const { return spans_; }
  // A step due at `deadline` went out `lateness` after it; beyond `budget` it opens or grows a
  // span, which lasts `settle` past the catch-up (the frames queued meanwhile are read then).
  void record(SimTime deadline, SimTime lateness, SimTime budget, SimTime settle);

 private:
  std::vector<Span> spans_;
  bool open_ = false;  // the last step was late: its span is still growing
};

// The bench's own timing over a real-time run, for the report.
struct BenchTiming {
  std::uint64_t steps = 0, frames = 0;
  std::uint64_t late_steps = 0;    // lateness > budget
  std::uint64_t missed = 0;        // lateness >= one step: the next deadline had passed
  double step_p50_us = 0, step_p99_us = 0, step_max_us = 0;     // step lateness
  double frame_p50_us = 0, frame_p99_us = 0, frame_max_us = 0;  // each frame sent: out − its publish deadline
  double work_p50_us = 0, work_p99_us = 0, work_max_us = 0;     // the bench's own work per step: taps, plant, sensors
  SimTime budget;
  std::string scheduling;  // "SCHED_FIFO 50, memory locked" or "normal (SCHED_FIFO refused: …)"
  std::uint64_t before_start = 0;  // frames the firmware sent before t = 0, not judged
  bool reset_before_start = false;  // the firmware was reset before t = 0
};

class RealtimePacer {
 public:
  RealtimePacer(const RealtimeDef& def, SimTime step);
  ~RealtimePacer();  // restores the scheduling it changed
  RealtimePacer(const RealtimePacer&) = delete;
  RealtimePacer& operator=(const RealtimePacer&) = delete;

  // Applies the scheduling asked for; with `reset` (BENCH_CONTROL Reset, when reset_at_start)
  // sends it and waits reset_settle; takes what `link` holds from before the run (counted, not
  // judged) and starts the clock: t = 0 is now. Idempotent.
  void start(fwif::Transport& link, const fwif::CanFrame* reset = nullptr);
  bool started() const { return started_; }
  // Reads the firmware's frames until t's deadline, each with its arrival time; Closed/Error
  // as the link says, Timeout when nothing arrived for silence_timeout, else Ok.
  fwif::IoStatus readUntil(SimTime t, fwif::Transport& link, std::vector<fwif::TimedFrame>& out);
  // Sends t's frames (at its deadline: readUntil came first) and records the step's lateness.
  fwif::IoStatus send(SimTime t, fwif::Transport& link, std::span<const fwif::CanFrame> frames);

  const BenchLateness& lateness() const { return lateness_; }
  BenchTiming timing() const;

 private:
  SimTime sinceStart(std::int64_t mono_ns) const;
  std::int64_t deadlineNs(SimTime t) const { return start_ns_ + t.count() * 1000; }
  void applyScheduling();
  void take(const fwif::Received& r, std::vector<fwif::TimedFrame>& out);
  void armTimer(std::int64_t deadline_ns);

  RealtimeDef def_;
  SimTime step_;
  int timer_fd_;                      // CLOCK_MONOTONIC timerfd, armed at each deadline
  bool started_ = false;
  std::int64_t start_ns_ = 0;         // CLOCK_MONOTONIC at t = 0
  std::int64_t realtime_offset_ = 0;  // CLOCK_REALTIME − CLOCK_MONOTONIC, for kernel receive stamps
  std::int64_t last_heard_ns_ = 0;    // the firmware's last frame (or the start)
  BenchLateness lateness_;
  std::vector<std::int64_t> step_us_, frame_us_;  // lateness of every step and frame, µs
  std::vector<std::int64_t> work_us_;             // from a step's send to the next wait, µs
  std::int64_t sent_ns_ = 0;                      // when the last step's frames went out
  std::uint64_t late_ = 0, missed_ = 0, before_start_ = 0;
  std::string scheduling_ = "normal";
  bool fifo_ = false, locked_ = false, stalled_ = false, reset_ = false;
  int old_policy_ = 0, old_priority_ = 0;
  unsigned long old_slack_ns_ = 0;
};

}  // namespace hil::bench
