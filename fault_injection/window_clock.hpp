#pragma once
// When a fault is active: its schedule turned into windows [open, close) as simulated time goes
// on. Random windows come from the fault's own seeded stream; event windows from the plant's
// truth and events (a serve starts when the serve wheel starts, a trip when a serve ends).

#include <span>

#include "common/random.hpp"
#include "fault_injection/fault_def.hpp"
#include "plant/events.hpp"
#include "plant/truth.hpp"

namespace hil::faults {

class WindowClock {
 public:
  WindowClock(const ScheduleDef& def, Rng rng);
  // Advances to t with what the plant did since the last call; true while the window is open.
  bool advance(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events);
  bool active() const { return active_; }
  SimTime opened() const { return open_; }   // the current (or last) window's opening
  SimTime closes() const { return close_; }  // its end (max: open to the end)

 private:
  void schedule(SimTime open);  // the next window opens at `open`
  ScheduleDef def_;
  Rng rng_;
  SimTime open_ = SimTime::max(), close_ = SimTime::max();
  bool active_ = false;
  int events_seen_ = 0;
  bool serving_ = false;
};

}  // namespace hil::faults
