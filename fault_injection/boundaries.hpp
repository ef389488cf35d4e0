#pragma once
// The run loop's named boundaries, where interceptors see and change what crosses them: the
// plant step (a clock tick, for schedules), sensor samples before they become frames, frames
// to the firmware as each plant step publishes them (before their SYNC, in either delivery),
// frames from the firmware after STEP_DONE, the actuator commands as the plant obeys them, and
// the text lines the bench writes on a serial port beside the link (GNSS as NMEA). Fault models are the first interceptors; anything that
// must act at one of these places (a recorder, a byte-level corrupter) registers the same way.
// The loop calls the interceptors of a boundary in registration order; with none registered
// the data pass untouched. Interceptors are owned elsewhere and outlive the loop.

#include <span>
#include <string>
#include <vector>

#include "common/sim_time.hpp"
#include "firmware_iface/can_frame.hpp"
#include "plant/events.hpp"
#include "plant/plant.hpp"
#include "plant/sensors/sensor_suite.hpp"
#include "plant/truth.hpp"

namespace hil::faults {

class StepInterceptor {
 public:
  virtual ~StepInterceptor() = default;
  // After each plant step, with its truth and the events of that step.
  virtual void afterStep(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events) = 0;
};

class SampleInterceptor {
 public:
  virtual ~SampleInterceptor() = default;
  // The samples the sensors published at t, changed in place (dropped, altered, held back,
  // held ones released when due).
  virtual void samples(SimTime t, std::vector<sensors::SensorSample>& samples) = 0;
};

class FrameInterceptor {
 public:
  virtual ~FrameInterceptor() = default;
  // The frames crossing the link at t, changed in place: to the firmware, those one plant step
  // published at t (called every step, also with none); from it, those of the stop at t.
  virtual void frames(SimTime t, std::vector<fwif::CanFrame>& frames) = 0;
};

class LineInterceptor {
 public:
  virtual ~LineInterceptor() = default;
  // A line (with its "\r\n") the bench writes at t on a serial port beside the link — a GNSS
  // NMEA sentence — changed in place, as its reader should get it.
  virtual void line(SimTime t, std::string& line) = 0;
};

class ActuatorInterceptor {
 public:
  virtual ~ActuatorInterceptor() = default;
  // The commands as the actuators obey them.
  virtual void wheels(plant::WheelCommand& cmd) const = 0;
  virtual void mechanisms(plant::MechanismCommand& cmd) const = 0;
};

struct Boundaries {
  std::vector<StepInterceptor*> plant_step;
  std::vector<SampleInterceptor*> sensor_sample;
  std::vector<FrameInterceptor*> frame_to_firmware;
  std::vector<FrameInterceptor*> frame_from_firmware;
  std::vector<ActuatorInterceptor*> actuator;
  std::vector<LineInterceptor*> serial_line;

  void afterStep(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events) const {
    for (StepInterceptor* i : plant_step) i->afterStep(t, truth, events);
  }
  void samples(SimTime t, std::vector<sensors::SensorSample>& s) const {
    for (SampleInterceptor* i : sensor_sample) i->samples(t, s);
  }
  void toFirmware(SimTime t, std::vector<fwif::CanFrame>& f) const {
    for (FrameInterceptor* i : frame_to_firmware) i->frames(t, f);
  }
  void fromFirmware(SimTime t, std::vector<fwif::CanFrame>& f) const {
    for (FrameInterceptor* i : frame_from_firmware) i->frames(t, f);
  }
  void serialLine(SimTime t, std::string& line) const {
    for (LineInterceptor* i : serial_line) i->line(t, line);
  }
  plant::WheelCommand wheels(plant::WheelCommand cmd) const {
    for (const ActuatorInterceptor* i : actuator) i->wheels(cmd);
    return cmd;
  }
  plant::MechanismCommand mechanisms(plant::MechanismCommand cmd) const {
    for (const ActuatorInterceptor* i : actuator) i->mechanisms(cmd);
    return cmd;
  }
};

}  // namespace hil::faults
