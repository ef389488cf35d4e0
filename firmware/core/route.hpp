#pragma once
// A collection route: the order the balls are picked up in, cut into trips. Every trip starts
// and ends at the clearing point (the origin), where the storage is emptied; no trip carries more
// than the storage holds. Fixed-size storage: no heap.

#include <cstdint>

#include "firmware/core/geometry.hpp"

namespace fw {

inline constexpr int kMaxBalls = 64;

struct Route {
  int balls = 0;                          // how many balls the route visits
  std::uint8_t order[kMaxBalls] = {};     // ball indices in pick-up order
  int trips = 0;
  std::uint8_t trip_start[kMaxBalls + 1] = {};  // trip k visits order[trip_start[k] .. trip_start[k+1])
  float length = 0.0f;                    // m, origin → … → origin, all trips
};

// Length of one trip from the origin through `balls[order[0..n)]` and back.
float tripLength(const Point* balls, const std::uint8_t* order, int n);
// Recomputes route.length from its order and trips.
float routeLength(const Point* balls, const Route& route);
// True when every ball appears exactly once, every trip is non-empty and within `capacity`.
bool validRoute(const Route& route, int balls, int capacity);

}  // namespace fw
