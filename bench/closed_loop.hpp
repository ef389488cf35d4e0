#pragma once
// The closed loop: plant, sensors and a firmware on a link, in lockstep or in real time — the one run loop.
// Each 1 ms plant step is followed by the sensors; the bench stops when the firmware asked to
// wake or, in exact delivery, when a sample is published; it sends the frames due (in latched
// delivery those published since the last stop, with their times) and SYNC(t), takes the
// firmware's frames up to STEP_DONE(t) and applies its commands at t. Everything crosses the catalogue's codec,
// in-process too. What crosses passes the interceptors registered at each named boundary (the
// scenario's faults first); every stop goes to the taps registered with the loop (checks,
// logs, pictures, progress, end conditions). A firmware that stops answering or goes away
// ends the run with that reason and the last time it reached; the bench itself never waits
// longer than the lockstep timeout.
// In real time (a firmware on its own clock: a board) there is no SYNC: every plant step is a
// stop at its wall-clock deadline (bench/realtime_pacer.hpp); the firmware's frames carry their
// arrival times, its commands apply at the next step, and a firmware silent for the realtime
// silence timeout hangs.

#include <cstdint>
#include <optional>
#include <string_view>
#include <span>
#include <vector>

#include "bench/actuation.hpp"
#include "bench/realtime_pacer.hpp"
#include "bench/tap.hpp"
#include "common/sim_time.hpp"
#include "fault_injection/boundaries.hpp"
#include "fault_injection/injector.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/lockstep.hpp"
#include "firmware_iface/transport.hpp"
#include "plant/plant.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace hil::fwlink {
class LinkedFirmware;
}

namespace hil::bench {

enum class Timing : std::uint8_t { Lockstep, Realtime };
std::span<const std::string_view> timingNames();  // "lockstep", "realtime"

struct ClosedLoopDef {
  plant::PlantDef plant;
  sensors::SensorSuiteDef sensors;
  std::vector<faults::FaultDef> faults;  // applied where samples and frames are produced
  std::uint64_t seed = 1;
  SimTime step = plant::kDefaultStep;
  fwif::LockstepOptions lockstep;
  Timing timing = Timing::Lockstep;
  RealtimeDef realtime;  // with Timing::Realtime
};

enum class LoopEnd : std::uint8_t {
  Reached,       // simulated the time asked for
  Ended,         // a tap's end condition held (Standby long enough, an interrupt)
  FirmwareHang,  // no STEP_DONE within the lockstep timeout
  FirmwareGone,  // the link closed: the firmware exited or crashed
  LinkError,
};

// One lockstep stop as it happened: what went to the firmware before SYNC(t), what came back
// before STEP_DONE(t) (also decoded: `decoded` and `undecodable` point into `from_firmware`), and
// the plant events since the previous stop; the taps see it as an Observation.
struct StopRecord {
  SimTime t;
  std::vector<fwif::TimedFrame> to_firmware;  // each with its publish time (t in exact delivery)
  std::vector<fwif::CanFrame> from_firmware;
  std::vector<SimTime> arrived;  // real time: when each of from_firmware arrived (lockstep: all at t)
  std::vector<DecodedFrame> decoded;
  std::vector<const fwif::CanFrame*> undecodable;
  std::span<const plant::PlantEvent> events;
  bool latched = false;  // the inputs went latched, with TIME_MARKs
};

class ClosedLoop {
 public:
  // `in_process`: a firmware on the other end of `link` in this thread (polled at each stop);
  // nullptr for a firmware in another process or on a board. The scenario's faults are
  // registered at the boundaries first.
  ClosedLoop(const ClosedLoopDef& def, const fwif::Catalogue& catalogue, fwif::Transport& link,
             fwlink::LinkedFirmware* in_process = nullptr);

  // Registers a tap: it observes every stop from now on, after the taps registered before it,
  // and must outlive the loop's runs.
  void addTap(StopTap& tap) { taps_.push_back(&tap); }
  // Where interceptors register (after the scenario's faults, which come first).
  faults::Boundaries& boundaries() { return boundaries_; }

  // Runs until simulated time `end`, a firmware failure or a tap's end condition; may be called
  // again to go on. The stop at which the firmware failed is observed too (with the frames it
  // sent before), and so is the stop at which a tap ended the run.
  LoopEnd runUntil(SimTime end);

  const plant::Plant& plant() const { return plant_; }
  const FirmwareState& firmware() const { return state_; }
  const std::vector<plant::PlantEvent>& events() const { return events_; }  // every plant event so far
  const faults::FaultInjector& faults() const { return faults_; }
  SimTime lastReached() const { return pacer_ ? reached_ : lockstep_.lastReached(); }
  std::uint64_t stops() const { return lockstep_.exchanges(); }
  const fwif::LockstepBench& lockstep() const { return lockstep_; }
  bool realtime() const { return pacer_.has_value(); }
  const RealtimePacer* pacer() const { return pacer_ ? &*pacer_ : nullptr; }  // real time only

 private:
  LoopEnd runLockstep(SimTime end);
  LoopEnd runRealtime(SimTime end);
  LoopEnd exchange(SimTime t);
  LoopEnd realtimeStop(SimTime t);
  void takeFirmwareFrames(SimTime t, bool apply);  // decodes stop_.from_firmware; applies its commands at t
  bool stopDue(SimTime t) const;
  bool notifyTaps();  // true: a tap ends the run
  void stepPlant();

  const fwif::Catalogue& catalogue_;
  plant::Plant plant_;
  sensors::SensorSuite sensors_;
  fwif::Transport& link_;
  fwif::LockstepBench lockstep_;
  std::optional<RealtimePacer> pacer_;  // real time: the wall clock's deadlines
  std::vector<fwif::TimedFrame> arrivals_;  // real time: read before a deadline
  std::vector<fwif::CanFrame> one_;         // real time: one arrival through the interceptors
  std::vector<fwif::CanFrame> sending_;     // real time: the inputs due at a deadline
  SimTime reached_ = SimTime::min();        // real time: the last stop completed
  SimTime time_sync_, next_time_mark_ = SimTime::max();  // real time: TIME_MARKs with the bench's time
  std::optional<fwif::CanFrame> start_reset_;             // real time: BENCH_CONTROL Reset before t = 0
  faults::FaultInjector faults_;
  faults::Boundaries boundaries_;
  std::vector<StopTap*> taps_;
  std::vector<sensors::SensorSample> samples_;  // this step's samples after the interceptors
  fwlink::LinkedFirmware* in_process_;
  const fwif::Message* control_;  // BENCH_CONTROL's message: never latched
  bool command_due_ = false;      // a BENCH_CONTROL is among inputs_
  SimTime step_;
  SimTime wakeup_ = SimTime::us(0);  // the firmware's next wake-up (first stop at t = 0)
  SimTime exchanged_at_ = SimTime::min();
  std::vector<fwif::CanFrame> step_frames_;  // published by the last plant step
  std::vector<fwif::TimedFrame> inputs_;     // published since the last stop
  std::vector<plant::PlantEvent> events_;
  std::size_t events_reported_ = 0;  // events_ up to here went out with an earlier stop
  StopRecord stop_;
  FirmwareState state_;
};

}  // namespace hil::bench
