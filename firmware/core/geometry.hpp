#pragma once
// Planar geometry in the firmware's world frame (metres, ENU about the clearing point).
// Single precision throughout: the Cortex-M4F has a single-precision FPU.

#include <cmath>

namespace fw {

struct Point {
  float x = 0.0f;
  float y = 0.0f;
};

inline float distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace fw
