#pragma once
// Lockstep, bench side. The bench owns time: for each stop it sends the frames due by t, then
// SYNC(t); the firmware sets its clock to t, handles its inputs, runs the tasks due, sends its
// outputs and answers STEP_DONE(t, next wake-up). The bench waits for STEP_DONE with a
// wall-clock timeout, so a hung firmware becomes a verdict (with the last time it reached),
// never a hung bench. The bench need only stop when a frame is due or the firmware asked to
// wake, so a 1 ms plant step does not cost a round trip per millisecond.
// Delivery: a firmware that declares `latched` (LOCKSTEP_MODE) takes the inputs published since
// the last stop at its next wake-up, each group after a TIME_MARK with its publish time, so the
// bench stops only when the firmware asked to wake (temporal decoupling, as in SystemC TLM's
// quantum or FMI's communication points); `exact`, the default, hands every input over at its
// publish time. A scenario may force either. Commands to the firmware (BENCH_CONTROL) are never
// latched: the closed loop stops at their publish time, since a firmware acts on them at once.

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "common/sim_time.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/transport.hpp"

namespace hil::fwif {

// A frame on its way to the firmware, with the simulated time it was published.
struct TimedFrame {
  SimTime at;
  CanFrame frame;
};

enum class Delivery : std::uint8_t {
  Declared,  // as the firmware declares in LOCKSTEP_MODE; exact until it does
  Exact,     // every input at its publish time: the bench stops whenever one is due
  Latched,   // inputs at the firmware's wake-ups, each group after a TIME_MARK with its time
};

struct LockstepOptions {
  Delivery delivery = Delivery::Declared;
  std::chrono::milliseconds step_timeout{2000};  // wall-clock wait for STEP_DONE
  // On a bus (SocketCAN) a firmware still starting misses frames sent before it opened its
  // socket: the first SYNC is then repeated every first_sync_retry (0: never) until answered,
  // for up to first_step_timeout (0: step_timeout). A late answer to a repeat is ignored as stale.
  std::chrono::milliseconds first_sync_retry{0};
  std::chrono::milliseconds first_step_timeout{0};
};

struct StepOutcome {
  enum class Status : std::uint8_t {
    Done,     // STEP_DONE(t) arrived
    Timeout,  // no STEP_DONE(t) within step_timeout: the firmware hangs
    Closed,   // the link went away: the firmware crashed or exited
    Error,    // the link failed
  };
  Status status = Status::Done;
  std::vector<CanFrame> from_firmware;  // in arrival order, STEP_DONE itself excluded
  SimTime next_wakeup = SimTime::max(); // when the firmware next needs to run; max(): not asked
};

class LockstepBench {
 public:
  // Throws ConfigError when the catalogue does not bind SYNC and STEP_DONE's times, or when
  // latched delivery is forced and it does not bind TIME_MARK's.
  LockstepBench(Transport& link, const Catalogue& catalogue, LockstepOptions options = {});

  // One stop at simulated time t: begin() then finish(). Inputs without a time were published at t.
  StepOutcome step(SimTime t, std::span<const CanFrame> inputs);
  // Sends the inputs (in latched delivery each group of one publish time after its TIME_MARK)
  // and SYNC(t); t must not be earlier than the last stop, nor an input later than t (else
  // std::invalid_argument). Between begin() and finish() an in-process firmware sharing the
  // bench's thread runs its step.
  StepOutcome::Status begin(SimTime t, std::span<const TimedFrame> inputs);
  // Collects the firmware's frames until STEP_DONE(t) or the timeout.
  StepOutcome finish();

  SimTime lastReached() const { return reached_; }  // the last t the firmware confirmed
  std::uint64_t staleStepDones() const { return stale_; }  // STEP_DONEs for another time, ignored
  std::uint64_t lastStaleTime() const { return last_stale_us_; }  // µs (the catalogue's width) the last of them named
  std::uint64_t exchanges() const { return exchanges_; }
  // Whether the next stop's inputs go latched (forced, or declared and TIME_MARK bound).
  bool latched() const;
  // What the firmware declared in LOCKSTEP_MODE, if it did (the latest declaration counts; a
  // BENCH_CONTROL Reset sent to it forgets it: the restarted firmware declares again).
  std::optional<Delivery> declared() const { return declared_; }
  const LockstepOptions& options() const { return options_; }
  std::uint64_t timeMarks() const { return marks_; }  // TIME_MARKs sent
  // TIME_MARK(t), the time modulo the link's width (also a real-time bench's clock for a
  // free-running firmware); false when the catalogue has no TIME_MARK.
  bool timeMark(SimTime t, CanFrame& out) const;

 private:
  Transport& link_;
  const Catalogue& catalogue_;
  LockstepOptions options_;
  void noteDeclaration(const GroupValues& lockstep_mode);  // a LOCKSTEP_MODE the firmware sent
  void forgetDeclarationOnReset(std::span<const TimedFrame> inputs);

  std::vector<CanFrame> batch_;  // inputs + SYNC, sent together
  std::vector<TimedFrame> untimed_;  // step()'s inputs, stamped with t
  std::uint64_t time_mask_;      // SYNC/STEP_DONE carry simulated µs modulo 2^bits
  SimTime pending_ = SimTime::min();  // t of the begin() awaiting its finish()
  bool begun_ = false;
  SimTime reached_ = SimTime::min();
  std::uint64_t stale_ = 0;
  std::uint64_t last_stale_us_ = 0;
  std::uint64_t exchanges_ = 0;
  bool marks_bound_ = false;  // the catalogue has TIME_MARK (and LOCKSTEP_MODE)
  std::optional<Delivery> declared_;
  std::uint64_t marks_ = 0;
};

// "declared", "exact", "latched": Delivery's names in scenarios and reports, in its order.
std::span<const std::string_view> deliveryNames();

// NextWakeupUs value meaning "nothing to do until new input".
inline constexpr std::uint32_t kNoWakeup = 0xFFFFFF;

}  // namespace hil::fwif
