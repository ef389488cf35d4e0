#pragma once
// A planar pose in the world frame. The world frame is ENU about the clearing point: x east,
// y north, heading counter-clockwise from +x (so 0 faces east and pi/2 faces north).

#include <cmath>

#include <Eigen/Core>

namespace hil {

struct Pose2 {
  Eigen::Vector2d position{0.0, 0.0};  // m
  double heading = 0.0;                // rad

  Eigen::Vector2d forward() const { return {std::cos(heading), std::sin(heading)}; }
  Eigen::Vector2d left() const { return {-std::sin(heading), std::cos(heading)}; }
  // A point given in the body frame (x forward, y left) expressed in the world frame.
  Eigen::Vector2d toWorld(const Eigen::Vector2d& body) const {
    return position + body.x() * forward() + body.y() * left();
  }
  // The paper's eq. 6: a world point in the body frame.
  Eigen::Vector2d toBody(const Eigen::Vector2d& world) const {
    const Eigen::Vector2d d = world - position;
    return {d.dot(forward()), d.dot(left())};
  }
};

}  // namespace hil
