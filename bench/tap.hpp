#pragma once
// One stream, many listeners: at every lockstep stop the closed loop hands one Observation to
// each tap registered with it, in registration order — the checks, the trajectory, the frame
// log, the progress line, the end conditions. Taps read; they never change the run (what may
// change it registers as an interceptor at a boundary: fault_injection/boundaries.hpp). A tap
// that is an end condition says so after the stop, and the loop ends there.

#include <cstddef>
#include <cstdint>
#include <span>

#include "bench/firmware_state.hpp"
#include "common/sim_time.hpp"
#include "firmware_iface/can_frame.hpp"
#include "firmware_iface/lockstep.hpp"
#include "plant/events.hpp"
#include "plant/truth.hpp"

namespace hil::bench {

class BenchLateness;

struct Observation {
  SimTime t;
  const plant::Truth& truth;                           // at t
  std::span<const plant::PlantEvent> events;           // since the previous stop
  std::span<const DecodedFrame> from_firmware;         // decoded, in arrival order
  std::span<const fwif::TimedFrame> to_firmware;       // delivered before SYNC(t), faults applied, with publish times
  std::span<const fwif::CanFrame* const> undecodable;  // firmware frames the catalogue could not decode
  std::span<const fwif::CanFrame> received;            // every firmware frame before STEP_DONE(t), as received
  const FirmwareState& firmware;                       // the loop's decoded state after this stop
  SimTime wakeup = SimTime::max();                     // when the firmware asked to run next (max: not asked)
  bool latched = false;                                // to_firmware went latched (publish times ≤ t), not each at its time
  const BenchLateness* bench = nullptr;                // real time: where the bench itself was late (lockstep: nullptr)
  std::span<const SimTime> arrived;                    // real time: when each of `received` arrived (lockstep: empty, all at t)
  std::uint64_t link_errors = 0;                       // the link's protocol errors so far: bytes or datagrams that were no frame
};

class StopTap {
 public:
  virtual ~StopTap() = default;
  virtual void observe(const Observation& o) = 0;
  // An end condition: true once the run should end after the stop just observed.
  virtual bool endsRun() const { return false; }
};

}  // namespace hil::bench
