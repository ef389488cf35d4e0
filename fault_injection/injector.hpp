#pragma once
// The injector: the scenario's faults applied at the single places where the bench produces what
// the firmware sees (sensor samples, before they become frames; frames, as they cross the link)
// and where it obeys what the firmware commands (wheel and mechanism commands). Each fault has
// its own random stream ("fault.<index>") from the run seed. With no fault defined every call
// returns at once, and with none active the data pass through untouched. Every window that
// opened is listed for the report.

#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "fault_injection/fault_def.hpp"
#include "fault_injection/window_clock.hpp"
#include "firmware_iface/can_frame.hpp"
#include "plant/plant.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace hil::faults {

struct AppliedWindow {
  std::string fault;  // its name
  SimTime opened, closed = SimTime::max();  // closed: max while still open at the end
};

class FaultInjector {
 public:
  FaultInjector(const std::vector<FaultDef>& faults, std::uint64_t seed);
  bool empty() const { return faults_.empty(); }

  // Once per plant step, after it.
  void advance(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events);
  // The samples the sensors published at t, as the firmware should get them (some dropped,
  // changed or held back; held samples come out when due).
  void sensors(std::span<const sensors::SensorSample> in, SimTime t, std::vector<sensors::SensorSample>& out);
  // Frames crossing the link at a stop; a firmware reset adds BENCH_CONTROL Reset (`reset`,
  // encoded by the caller's catalogue) to the frames to the firmware.
  void toFirmware(std::vector<fwif::CanFrame>& frames, SimTime t, const fwif::CanFrame& reset);
  void fromFirmware(std::vector<fwif::CanFrame>& frames, SimTime t);
  // Commands as the actuators obey them.
  plant::WheelCommand wheels(plant::WheelCommand cmd) const;
  plant::MechanismCommand mechanisms(plant::MechanismCommand cmd) const;

  const std::vector<AppliedWindow>& windows() const { return windows_; }

 private:
  struct Active {
    FaultDef def;
    WindowClock clock;
    Rng rng;
    bool was_active = false;
    bool reset_sent = false;
    std::uint64_t samples = 0;                 // seen in the window (rate)
    std::optional<sensors::SensorSample> held; // stuck: the last sample before the window
    Eigen::Vector2d jump{0.0, 0.0};            // m east/north, drawn when the window opens
    std::int64_t slip_left = 0, slip_right = 0; // counts withheld so far
    std::optional<sensors::EncoderSample> last_encoders;
  };
  bool apply(Active& f, sensors::SensorSample& s, SimTime t);  // false: drop it
  void frames(std::vector<fwif::CanFrame>& frames, Target target, SimTime t);

  std::vector<Active> faults_;
  std::vector<AppliedWindow> windows_;
  std::vector<std::size_t> window_of_;  // per fault: index into windows_ of its open window
  struct Held {
    SimTime due;
    sensors::SensorSample sample;
  };
  std::deque<Held> delayed_;
  struct HeldFrame {
    SimTime due;
    Target target;
    fwif::CanFrame frame;
  };
  std::deque<HeldFrame> held_frames_;  // frame delay: in order, released at the first stop due
};

}  // namespace hil::faults
