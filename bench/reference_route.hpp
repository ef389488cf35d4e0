#pragma once
// The bench's own route planner, the yardstick of the route check: every ball visited once, in
// trips of at most `capacity` balls, each from and back to the clearing point, as short as it can
// find. It is independent of the firmware's planner by method as well as by code: giant tours
// built nearest-first from several starts and improved by 2-opt, each cut into trips by an exact
// split (dynamic programming over the cut points), each trip then put in its exact best order
// (Held–Karp, for trips of up to kExactTrip balls). The result is an upper bound on the optimum
// and, on the bench's fields, close to it (tests/bench/reference_route_test.cpp compares it with
// exhaustive search on small fields).

#include <span>
#include <vector>

#include <Eigen/Core>

namespace hil::bench {

struct ReferenceRoute {
  double length = 0.0;                  // m, all trips, clearing point to clearing point
  std::vector<std::vector<int>> trips;  // ball indices into the input, in visiting order
};

inline constexpr int kExactTrip = 12;  // balls; longer trips keep their 2-opt order

// Throws std::invalid_argument for capacity < 1.
ReferenceRoute referenceRoute(std::span<const Eigen::Vector2d> balls, const Eigen::Vector2d& clearing, int capacity);

// The shortest single trip from `clearing` through every one of `balls` and back, m (exact up to
// kExactTrip balls).
double shortestTrip(std::span<const Eigen::Vector2d> balls, const Eigen::Vector2d& clearing);

// The length of `trips` over `balls` (each trip from and back to `clearing`), m.
double routeLength(std::span<const Eigen::Vector2d> balls, const Eigen::Vector2d& clearing,
                   const std::vector<std::vector<int>>& trips);

}  // namespace hil::bench
