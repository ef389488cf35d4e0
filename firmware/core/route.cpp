#include "firmware/core/route.hpp"

namespace fw {

float tripLength(const Point* balls, const std::uint8_t* order, int n) {
  if (n == 0) return 0.0f;
  const Point origin{};
  float len = distance(origin, balls[order[0]]);
  for (int i = 1; i < n; ++i) len += distance(balls[order[i - 1]], balls[order[i]]);
  return len + distance(balls[order[n - 1]], origin);
}

float routeLength(const Point* balls, const Route& r) {
  float len = 0.0f;
  for (int k = 0; k < r.trips; ++k)
    len += tripLength(balls, r.order + r.trip_start[k], r.trip_start[k + 1] - r.trip_start[k]);
  return len;
}

bool validRoute(const Route& r, int balls, int capacity) {
  if (r.balls != balls || r.trips < (balls > 0 ? 1 : 0) || r.trip_start[0] != 0 || r.trip_start[r.trips] != balls)
    return false;
  bool seen[kMaxBalls] = {};
  for (int i = 0; i < balls; ++i) {
    if (r.order[i] >= balls || seen[r.order[i]]) return false;
    seen[r.order[i]] = true;
  }
  for (int k = 0; k < r.trips; ++k) {
    const int n = r.trip_start[k + 1] - r.trip_start[k];
    if (n < 1 || n > capacity) return false;
  }
  return true;
}

}  // namespace fw
