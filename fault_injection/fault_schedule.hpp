#pragma once
// The scenario's faults and when each is active: one WindowClock per fault, advanced after
// every plant step, and the list of every window that opened (for the report). The boundary
// parts of the injector (sensor_faults, frame_faults, actuator_faults) read the same faults and
// keep their per-window state here, so each fault has one random stream ("fault.<index>")
// drawn in one order whatever boundary it acts at.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/random.hpp"
#include "fault_injection/boundaries.hpp"
#include "fault_injection/fault_def.hpp"
#include "fault_injection/window_clock.hpp"

namespace hil::faults {

struct AppliedWindow {
  std::string fault;  // its name
  SimTime opened, closed = SimTime::max();  // closed: max while still open at the end
};

struct ActiveFault {
  FaultDef def;
  WindowClock clock;
  Rng rng;
  Rng line_rng{0};       // "fault.<index>.line": its draws on serial lines, apart from the samples'
                         // (a run with NMEA sends the firmware what one without it does)
  bool active = false;   // its window is open at the last step
  // Per-window state, reset when a window opens:
  std::uint64_t samples = 0;                  // Rate: samples seen in the window
  bool reset_sent = false;                    // Reset: sent once per window
  Eigen::Vector2d jump{0.0, 0.0};             // Jump: m east/north, drawn at the opening
  // State that lives across windows:
  std::optional<sensors::SensorSample> held;  // Stuck: the last sample before the window
  std::int64_t slip_left = 0, slip_right = 0; // Slip: counts withheld so far
  std::optional<sensors::EncoderSample> last_encoders;
};

class FaultSchedule final : public StepInterceptor {
 public:
  FaultSchedule(const std::vector<FaultDef>& faults, std::uint64_t seed);

  void afterStep(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events) override;

  bool empty() const { return faults_.empty(); }
  std::span<ActiveFault> faults() { return faults_; }
  std::span<const ActiveFault> faults() const { return faults_; }
  const std::vector<AppliedWindow>& windows() const { return windows_; }

 private:
  std::vector<ActiveFault> faults_;
  std::vector<AppliedWindow> windows_;
  std::vector<std::size_t> window_of_;  // per fault: index into windows_ of its open window
};

}  // namespace hil::faults
