#pragma once
// The route: the route the firmware collected along (s_p) and the distance it drove, each against
// the bench's own reference route through the true ball positions (bench/reference_route.hpp),
// with the same trip capacity and clearing point. Independent of the firmware's planner, so a
// planner that doubles its routes fails here even though T_limit = 2 s_p / v0 doubles with it.
// Its budgets as a scenario sets them (`checks: {route: …}`), listed once in describe().

#include <memory>
#include <string>

#include "bench/checks/check.hpp"

namespace hil::bench {

struct RouteCheckDef {
  static constexpr const char* kName = "route";
  static constexpr const char* kAbout = "the collected route and the distance driven against the bench's own route through the true balls";

  bool enabled = true;
  double max_order_ratio = 1.07;   // s_p / its trips each in their best order, at most (the reference: ≤ 1.048 on seeds 1–30)
  double max_ratio = 2.0;          // s_p / reference route length, at most
  double max_driven_ratio = 2.1;   // distance driven outside serves / reference route length, at most
  int capacity = -1;               // balls per trip of the reference route; -1: the storage track's capacity

  template <class A>
  void describe(A& a) {
    a.field("enabled", enabled, "", "false: not checked");
    a.field("max_order_ratio", max_order_ratio, "", "s_p / the same trips, each in its best order, at most");
    a.field("max_ratio", max_ratio, "", "s_p (the route through the balls in their collected order) / the reference route, at most");
    a.field("max_driven_ratio", max_driven_ratio, "", "distance driven outside serves / the reference route, at most");
    a.field("capacity", capacity, "balls", "per trip of the reference route; -1: the storage track's capacity");
  }

  void validate(const std::string& at) const;  // throws ConfigError
};

std::unique_ptr<Check> makeCheck(const RouteCheckDef& def, const CheckContext& context);

}  // namespace hil::bench
