// The route oracle. The reference is planned once, from the balls on the floor at the start; it
// is what a planner that knew every ball could do, so the ratios also carry what the firmware
// cannot know (balls it has not seen yet): the budgets leave room for that.
#include "bench/checks/route_check.hpp"

#include <cstdio>

#include "bench/checks/collected_route.hpp"
#include "bench/reference_route.hpp"
#include "common/error.hpp"
#include "plant/plant_def.hpp"

namespace hil::bench {
namespace {

class RouteCheck final : public Check {
 public:
  RouteCheck(const RouteCheckDef& def, int capacity) : def_(def), capacity_(capacity) {
    r_.name = RouteCheckDef::kName;
    char b[160];
    std::snprintf(b, sizeof b, "s_p <= %.2f x its trips in their best order and <= %.2f x the reference route (trips of %d); driven <= %.2f x",
                  def.max_order_ratio, def.max_ratio, capacity, def.max_driven_ratio);
    r_.budget = b;
  }

  void observe(const Observation& o) override { route_.observe(o); }

  CheckResult finish(SimTime end, bool) override {
    route_.finish();
    if (route_.balls() == 0) {
      r_.summary = "not judged: no balls on the floor";
      return r_;
    }
    const ReferenceRoute ref = referenceRoute(route_.startBalls(), Eigen::Vector2d::Zero(), capacity_);
    const double ratio = route_.routeMetres() / ref.length, driven_ratio = route_.drivenMetres() / ref.length;
    double shortest = 0.0;  // each collected trip in its best order
    for (const std::vector<Eigen::Vector2d>& trip : route_.trips()) shortest += shortestTrip(trip, Eigen::Vector2d::Zero());
    const double order_ratio = shortest > 0.0 ? route_.routeMetres() / shortest : 1.0;
    char b[300];
    if (order_ratio > def_.max_order_ratio) {
      std::snprintf(b, sizeof b, "s_p %.2f m is %.2f x its trips in their best order (%.2f m)", route_.routeMetres(), order_ratio, shortest);
      fail(r_, end, b);
    }
    if (ratio > def_.max_ratio) {
      std::snprintf(b, sizeof b, "s_p %.2f m is %.2f x the reference route %.2f m", route_.routeMetres(), ratio, ref.length);
      fail(r_, end, b);
    }
    if (driven_ratio > def_.max_driven_ratio) {
      std::snprintf(b, sizeof b, "drove %.2f m, %.2f x the reference route %.2f m", route_.drivenMetres(), driven_ratio, ref.length);
      fail(r_, end, b);
    }
    std::snprintf(b, sizeof b, "reference %.2f m in %zu trips; s_p %.2f m (%.2f x; %.3f x its trips in their best order), driven %.2f m (%.2f x)%s",
                  ref.length, ref.trips.size(), route_.routeMetres(), ratio, order_ratio, route_.drivenMetres(), driven_ratio,
                  route_.done() ? "" : "; not every ball was cleared, so both cover part of the field");
    r_.summary = b;
    r_.metrics = {{"reference_m", ref.length},
                  {"reference_trips", static_cast<double>(ref.trips.size())},
                  {"route_ratio", ratio},
                  {"order_ratio", order_ratio},
                  {"driven_ratio", driven_ratio}};
    return r_;
  }

 private:
  RouteCheckDef def_;
  int capacity_;
  CheckResult r_;
  CollectedRoute route_;
};

}  // namespace

void RouteCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_ratio >= 1.0, "max_ratio", "must be >= 1 (the reference is no longer than the best route it finds)", max_ratio);
  v.check(max_order_ratio >= 1.0, "max_order_ratio", "must be >= 1", max_order_ratio);
  v.check(max_driven_ratio >= 1.0, "max_driven_ratio", "must be >= 1", max_driven_ratio);
  v.check(capacity == -1 || capacity >= 1, "capacity", "must be >= 1, or -1 for the track's capacity", capacity);
}

std::unique_ptr<Check> makeCheck(const RouteCheckDef& def, const CheckContext& context) {
  return std::make_unique<RouteCheck>(def, def.capacity > 0 ? def.capacity : context.plant.storage.track_capacity);
}

}  // namespace hil::bench
