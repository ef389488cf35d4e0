#pragma once
// The ball map: the firmware's MAP_BALL entries against the balls really on the floor — no
// confirmed entry without a ball (ghosts), and confirmed entries where the balls are, as the
// robot sees them from where it believes it is, with no scale error across the view or in
// range. Its budgets as a scenario sets them (`checks: {map: …}`), listed once in describe();
// the check itself is in map_check.cpp.

#include <memory>
#include <string>

#include "bench/checks/check.hpp"
#include "common/sim_time.hpp"

namespace hil::bench {

struct MapCheckDef {
  static constexpr const char* kName = "map";
  static constexpr const char* kAbout = "the firmware's ball map (MAP_BALL): no ghosts, entries where the balls are, at their scale";

  // Stereo depth error grows with range (as Z², averaged down by repeated sightings), so the
  // per-entry tolerances grow with the entry's range r from the robot: radius + per_m · r.
  // Defaults: the reference firmware on the shipped scenarios, seeds 1–10, has no ghost (every
  // entry's nearest true ball within 0.10 m + 0.08 r), errors at most 72 % of their tolerance,
  // a mean of at most 0.035 m, a bias of at most 0.011 m and scale errors of at most 0.017
  // (lateral) and 0.020 (depth); the budgets leave ≥ ×1.6 (ghosts, out to the camera's 4.5 m),
  // ×1.4 (each error), ×1.7 (mean), ×2.7 (bias) and ×1.5 (scale) above that.
  bool enabled = true;
  SimTime max_age = SimTime::s(1);  // entries last seen longer ago are not judged (the estimate has moved since)
  double ghost_radius = 0.30;       // m: a confirmed entry with no true ball within ghost_radius + ghost_per_m · r is a ghost
  double ghost_per_m = 0.10;        // m per m of range
  double mean = 0.06;               // m, mean error of the judged confirmed entries
  double max = 0.20;                // m: each entry's error at most max + max_per_m · r
  double max_per_m = 0.08;          // m per m of range
  double bias = 0.03;               // m, length of the mean error vector in the robot's frame
  double scale = 0.03;              // m of error per m of the ball's offset, forward and left (the slope of error on offset)

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_age", max_age, "", "entries last seen longer ago are not judged");
    a.field("ghost_radius", ghost_radius, "m", "a confirmed entry with no true ball within ghost_radius + ghost_per_m · range is a ghost");
    a.field("ghost_per_m", ghost_per_m, "m/m", "the ghost radius's growth per metre of the entry's range");
    a.field("mean", mean, "m", "mean error of the judged confirmed entries, relative to the robot");
    a.field("max", max, "m", "each entry's error at most max + max_per_m · range");
    a.field("max_per_m", max_per_m, "m/m", "its growth per metre of the entry's range");
    a.field("bias", bias, "m", "length of their mean error vector in the robot's frame");
    a.field("scale", scale, "m/m", "their error's slope against the ball's offset, forward and left: a stretched or shrunk map");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const MapCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
