#pragma once
// The collection system: a rubber-ring brush across the front flicks any ball it touches up a
// ramp past the lift friction wheel and out of the collector exit onto the turntable.
// In the plant the brush is a sensor region ahead of the chassis front face; a ball touching it
// while the brush motor runs (and the storage can take it) leaves the floor and is in transit.

#include <deque>
#include <string>
#include <vector>

#include "common/sim_time.hpp"
#include "plant/ball.hpp"

class b2Body;

namespace hil::plant {

struct ChassisDef;

struct CollectorDef {
  double brush_width = 0.26;                 // m, across the front; a 260 mm rubber-ring roller
  double brush_reach = 0.03;                 // m, how far the brush reaches ahead of the front face
  SimTime transit_time = SimTime::ms(300);   // brush → ramp → lift wheel → exit onto the turntable

  // The keys of `plant.collector` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("brush_width", brush_width, "m", "across the front");
    a.field("brush_reach", brush_reach, "m", "how far the brush reaches ahead of the front face");
    a.field("transit_time", transit_time, "", "brush to turntable");
  }

  void validate(const std::string& at = "collector") const;
};

class Collector {
 public:
  explicit Collector(const CollectorDef& def) : def_(def) {}

  // Adds the brush as a sensor fixture on the chassis body.
  void attachBrush(b2Body& chassis, const ChassisDef& chassis_def) const;

  void capture(BallId id, SimTime now) { transit_.push_back({id, now + def_.transit_time}); }
  // Moves the balls whose transit has ended by `now` into `out`, oldest first.
  void takeArrived(SimTime now, std::vector<BallId>& out);
  int inTransit() const { return static_cast<int>(transit_.size()); }

 private:
  struct Transit {
    BallId id;
    SimTime arrives;
  };
  CollectorDef def_;
  std::deque<Transit> transit_;
};

}  // namespace hil::plant
