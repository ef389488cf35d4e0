#pragma once
// Where a detected ball is, from one stereo detection: undistort both pixels (the inverse of the
// OpenCV distortion model, by fixed-point iteration), then two depth estimates along the left
// camera's ray — stereo (Z = B / disparity) and the ray's intersection with the plane of ball
// centres (the ball lies on the floor) — fused by their variances, which grow as Z² for both
// (stereo with 1/B, the ground ray with 1/camera height). A detection whose disparity differs
// from the one its floor depth predicts by more than three sigma is not a ball on the floor (a
// ghost, or a mismatched pair) and is rejected. The horizontal angle
// of the undistorted pixel is the paper's eq. 3: x_n = (u − c_x)/f_x = tan θ.

#include "firmware/core/config.hpp"
#include "firmware/core/geometry.hpp"

namespace fw {

struct Located {
  bool ok = false;
  Point body;          // m, ball centre in the body frame (x forward, y left)
  float range = 0.0f;  // m from the robot's centre
};

class StereoLocator {
 public:
  StereoLocator(const CameraConfig& camera, float ball_radius);
  Located locate(float u_left, float v_left, float u_right, float v_right) const;
  // Normalised, undistorted image coordinates of a pixel.
  void undistort(float u, float v, float& x, float& y) const;
  // True when a body-frame floor ball should be in both images (with a margin), in range.
  bool expectsToSee(Point body) const;

 private:
  CameraConfig cam_;
  float ball_radius_;
  float sin_pitch_, cos_pitch_;
};

}  // namespace fw
