#include "firmware/core/stereo_locator.hpp"

#include <cmath>

namespace fw {

StereoLocator::StereoLocator(const CameraConfig& camera, float ball_radius)
    : cam_(camera), ball_radius_(ball_radius), sin_pitch_(std::sin(camera.pitch)), cos_pitch_(std::cos(camera.pitch)) {}

void StereoLocator::undistort(float u, float v, float& x, float& y) const {
  const float xd = (u - cam_.cx) / cam_.fx, yd = (v - cam_.cy) / cam_.fy;
  x = xd;
  y = yd;
  for (int i = 0; i < 8; ++i) {
    const float r2 = x * x + y * y;
    const float radial = 1.0f + r2 * (cam_.k1 + r2 * (cam_.k2 + r2 * cam_.k3));
    const float dx = 2.0f * cam_.p1 * x * y + cam_.p2 * (r2 + 2.0f * x * x);
    const float dy = cam_.p1 * (r2 + 2.0f * y * y) + 2.0f * cam_.p2 * x * y;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
}

Located StereoLocator::locate(float u_left, float v_left, float u_right, float v_right) const {
  float xl, yl, xr, yr;
  undistort(u_left, v_left, xl, yl);
  undistort(u_right, v_right, xr, yr);
  // Camera frame (x right, y down, z along the optical axis) → body (x forward, y left, z up).
  const float dir_x = -sin_pitch_ * yl + cos_pitch_;
  const float dir_y = -xl;
  const float dir_z = -cos_pitch_ * yl - sin_pitch_;
  const float drop = cam_.height_above_floor - ball_radius_;  // camera above the ball centres
  const float disparity = xl - xr;
  if (dir_z >= -1e-3f || disparity <= 0.0f) return {};
  const float z_ground = drop / -dir_z;
  const float z_stereo = cam_.baseline / disparity;
  // Gate on the disparity the floor depth predicts: its noise is fixed in pixels, where a gate on
  // depth would widen as Z² and let any small-disparity ghost through.
  const float sigma_n = cam_.pixel_sigma / cam_.fx;  // normalised pixel noise
  const float sd_disparity = 1.41421356f * sigma_n;
  if (std::fabs(disparity - cam_.baseline / z_ground) > 3.0f * sd_disparity) return {};
  // Fuse the two depths by their variances at this depth (both grow as Z²).
  const float sd_ground = z_ground * z_ground * cos_pitch_ / drop * sigma_n;
  const float sd_stereo = z_ground * z_ground / cam_.baseline * sd_disparity;
  const float w_ground = 1.0f / (sd_ground * sd_ground), w_stereo = 1.0f / (sd_stereo * sd_stereo);
  const float z = (w_ground * z_ground + w_stereo * z_stereo) / (w_ground + w_stereo);
  Located out;
  out.body = {cam_.mount_x + z * dir_x, cam_.mount_y + 0.5f * cam_.baseline + z * dir_y};
  out.range = std::hypot(out.body.x, out.body.y);
  out.ok = out.range <= cam_.max_range;
  return out;
}

bool StereoLocator::expectsToSee(Point body) const {
  const float dx = body.x - cam_.mount_x, dy = body.y - cam_.mount_y;
  const float dz = ball_radius_ - cam_.height_above_floor;
  const float zc = cos_pitch_ * dx - sin_pitch_ * dz;  // along the optical axis
  if (zc < 0.3f || std::hypot(body.x, body.y) > 0.8f * cam_.max_range) return false;
  const float xn = (-dy) / zc, yn = (-sin_pitch_ * dx - cos_pitch_ * dz) / zc;
  const float margin = 0.8f;  // keep clear of the image edges, where the detector is weakest
  return std::fabs(xn) < margin * cam_.cx / cam_.fx && yn > -margin * cam_.cy / cam_.fy &&
         yn < margin * (static_cast<float>(cam_.height) - cam_.cy) / cam_.fy;
}

}  // namespace fw
