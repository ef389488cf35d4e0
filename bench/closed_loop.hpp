#pragma once
// The closed loop: plant, sensors and a firmware on a link, in lockstep. Each 1 ms plant step
// is followed by the sensors; the bench stops when a sample is published or the firmware asked
// to wake, sends the frames due and SYNC(t), takes the firmware's frames up to STEP_DONE(t) and
// applies its commands at t. Everything crosses the catalogue's codec, in-process too. A
// firmware that stops answering or goes away ends the run with that reason and the last time
// it reached; the bench itself never waits longer than the lockstep timeout.

#include <cstdint>
#include <span>
#include <vector>

#include "bench/actuation.hpp"
#include "fault_injection/injector.hpp"
#include "common/sim_time.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/frame_log.hpp"
#include "firmware_iface/lockstep.hpp"
#include "firmware_iface/transport.hpp"
#include "plant/plant.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace hil::fwlink {
class LinkedFirmware;
}

namespace hil::bench {

struct ClosedLoopDef {
  plant::PlantDef plant;
  sensors::SensorSuiteDef sensors;
  std::vector<faults::FaultDef> faults;  // applied where samples and frames are produced
  std::uint64_t seed = 1;
  SimTime step = plant::kDefaultStep;
  fwif::LockstepOptions lockstep;
};

enum class LoopEnd : std::uint8_t {
  Reached,       // simulated the time asked for
  FirmwareHang,  // no STEP_DONE within the lockstep timeout
  FirmwareGone,  // the link closed: the firmware exited or crashed
  LinkError,
};

// One lockstep stop as it happened: what went to the firmware before SYNC(t), what came back
// before STEP_DONE(t) (also decoded: `decoded` and `undecodable` point into `from_firmware`), and
// the plant events since the previous stop. The plant's truth at the stop is
// ClosedLoop::plant().truth() until the next call.
struct StopRecord {
  SimTime t;
  std::vector<fwif::CanFrame> to_firmware;
  std::vector<fwif::CanFrame> from_firmware;
  std::vector<DecodedFrame> decoded;
  std::vector<const fwif::CanFrame*> undecodable;
  std::span<const plant::PlantEvent> events;
};

class ClosedLoop {
 public:
  // `in_process`: a firmware on the other end of `link` in this thread (polled at each stop);
  // nullptr for a firmware in another process or on a board. `log` (optional) gets every frame.
  ClosedLoop(const ClosedLoopDef& def, const fwif::Catalogue& catalogue, fwif::Transport& link,
             fwlink::LinkedFirmware* in_process = nullptr, fwif::FrameLog* log = nullptr);

  // Runs until simulated time `end` (or a firmware failure); may be called again to go on.
  LoopEnd runUntil(SimTime end);
  // Runs to the next stop, or to `end` when none comes first; `stopped` says which. After a
  // stop, lastStop() describes it (valid until the next call), also the stop at which the
  // firmware failed (then with the frames it sent before). A failure ends the run.
  LoopEnd next(SimTime end, bool& stopped);
  const StopRecord& lastStop() const { return stop_; }

  const plant::Plant& plant() const { return plant_; }
  const FirmwareView& firmware() const { return view_; }
  const std::vector<plant::PlantEvent>& events() const { return events_; }  // every plant event so far
  const faults::FaultInjector& faults() const { return faults_; }
  SimTime lastReached() const { return lockstep_.lastReached(); }
  std::uint64_t stops() const { return lockstep_.exchanges(); }

 private:
  LoopEnd exchange(SimTime t);
  void stepPlant();

  const fwif::Catalogue& catalogue_;
  plant::Plant plant_;
  sensors::SensorSuite sensors_;
  fwif::LockstepBench lockstep_;
  faults::FaultInjector faults_;
  fwif::CanFrame reset_frame_;              // BENCH_CONTROL Reset, for firmware-reset faults
  std::vector<sensors::SensorSample> samples_;  // this step's samples after the faults
  fwlink::LinkedFirmware* in_process_;
  fwif::FrameLog* log_;
  SimTime step_;
  SimTime wakeup_ = SimTime::us(0);  // the firmware's next wake-up (first stop at t = 0)
  SimTime exchanged_at_ = SimTime::min();
  std::vector<fwif::CanFrame> inputs_;
  std::vector<plant::PlantEvent> events_;
  std::size_t events_reported_ = 0;  // events_ up to here went out with an earlier stop
  StopRecord stop_;
  FirmwareView view_;
};

}  // namespace hil::bench
