#pragma once
// A hand-made run for the checks' tests: frames the firmware "sent", the truth and events at
// each stop, handed to a check as the closed loop would (tests/bench/checks_test.cpp,
// map_check_test.cpp, oracle_checks_test.cpp).

#include <string>
#include <vector>

#include "bench/actuation.hpp"
#include "bench/checks/check.hpp"
#include "bench/firmware_state.hpp"
#include "firmware_iface/catalogue.hpp"
#include "plant/plant_def.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace hil::bench::test_feed {

using fwif::Group;

struct Feed {
  fwif::Catalogue cat = fwif::Catalogue::robot();
  plant::PlantDef plant;
  sensors::SensorSuiteDef sensors;
  plant::Truth truth;
  std::vector<fwif::CanFrame> frames;  // stable storage for the frames decoded below
  std::vector<DecodedFrame> decoded;
  std::vector<plant::PlantEvent> events;
  std::vector<fwif::TimedFrame> sensor_frames;  // what the firmware was sent at the stop
  FirmwareState state;
  SimTime wakeup = SimTime::max();  // what the firmware asked for at the stop
  const BenchLateness* bench = nullptr;  // a real-time run's record of the bench's own lateness

  CheckContext context() const { return {cat, plant, sensors}; }
  Feed() {
    truth.storage.track_capacity = 8;
    frames.reserve(100000);
  }
  void add(Group g, fwif::GroupValues v) {
    fwif::CanFrame f;
    cat.encode(g, v, f);
    frames.push_back(f);
    decoded.push_back({g, v, &frames.back()});
  }
  void at(Check& c, SimTime t, std::size_t sent = 0) {
    sensor_frames.assign(sent, fwif::TimedFrame{t, {}});
    for (DecodedFrame& d : decoded) {  // as the closed loop does in lockstep: arrived at the stop
      d.at = t;
      keepReport(d, t, state);
    }
    c.observe({t, truth, events, decoded, sensor_frames, {}, {}, state, wakeup, false, bench});
    decoded.clear();
    events.clear();
  }
  // A firmware that does everything on time, from 0 to `end`, with `wheel_period` between commands.
  void healthy(Check& c, SimTime end, SimTime wheel_period = SimTime::ms(5)) {
    int beat = 0;
    for (SimTime t; t < end; t += SimTime::ms(1)) {
      if (t.count() % wheel_period.count() == 0) add(Group::WheelCmd, {20.0, 20.0, 0.0});
      if (t.count() % 20000 == 0) {
        add(Group::MechCmd, {1, 1, 0, 0, 0});
        add(Group::PoseEst, {truth.chassis.pose.position.x(), truth.chassis.pose.position.y(), truth.chassis.pose.heading, 0});
        add(Group::MapBall, fwif::views::MapBall{}.values());  // an empty map: Count 0
      }
      if (t.count() % 100000 == 0) {
        add(Group::FwState, {4, static_cast<double>(beat++ % 256), 0, 0, 0, 0});
        add(Group::LoopTiming, {3, 40, 0, 0});
        add(Group::KernelTiming, {150, 160, 2100, 2200});
      }
      at(c, t, t.count() % 2000 == 0 ? 1 : 0);
    }
  }
};

inline bool mentions(const CheckResult& r, const std::string& text) {
  for (const Evidence& e : r.evidence)
    if (e.what.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace hil::bench::test_feed
