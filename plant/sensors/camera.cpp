#include "plant/sensors/camera.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>

namespace hil::sensors {

double CameraIntrinsics::halfFovX() const { return std::atan(cx / fx); }

void StereoCameraDef::validate(const std::string& at) const {
  const Validator v(at);
  rate.validate(v.path("rate"));
  const CameraIntrinsics& k = intrinsics;
  v.check(k.width > 0 && k.width <= 8192, "intrinsics.width", "must be in (0, 8192]", k.width);
  v.check(k.height > 0 && k.height <= 8192, "intrinsics.height", "must be in (0, 8192]", k.height);
  v.check(k.fx > 0.0 && k.fy > 0.0, "intrinsics.fx", "focal lengths must be > 0");
  v.check(k.cx > 0.0 && k.cx < k.width && k.cy > 0.0 && k.cy < k.height, "intrinsics.cx",
          "principal point must lie inside the image");
  for (double d : k.distortion) v.check(std::isfinite(d), "intrinsics.distortion", "must be finite");
  v.check(baseline > 0.0 && baseline < 1.0, "baseline", "must be in (0, 1) m", baseline);
  v.check(mount.allFinite(), "mount", "must be finite");
  v.check(height > 0.0 && height < 3.0, "height", "must be in (0, 3) m", height);
  v.check(pitch > -0.5 * kPi && pitch < 0.5 * kPi, "pitch", "must be in (-π/2, π/2)", pitch);
  v.check(max_range > 0.0, "max_range", "must be > 0", max_range);
  v.check(pixel_noise >= 0.0, "pixel_noise", "must be >= 0", pixel_noise);
  v.check(clutter_rate >= 0.0 && clutter_rate <= 16.0, "clutter_rate", "must be in [0, 16] per frame", clutter_rate);
  v.check(glint_rate >= 0.0 && glint_rate <= 16.0, "glint_rate", "must be in [0, 16] per frame", glint_rate);
  v.check(glint_frames >= 1 && glint_frames <= 1000, "glint_frames", "must be in [1, 1000]", glint_frames);
  v.check(miss_near >= 0.0 && miss_near <= 1.0, "miss_near", "must be in [0, 1]", miss_near);
  v.check(miss_far >= 0.0 && miss_far <= 1.0, "miss_far", "must be in [0, 1]", miss_far);
  v.check(ghost_rate >= 0.0 && ghost_rate <= 100.0, "ghost_rate", "must be in [0, 100]", ghost_rate);
  v.check(max_detections >= 0 && max_detections <= 255, "max_detections", "must be in [0, 255]",
          max_detections);
  v.check(body_height >= 0.0, "body_height", "must be >= 0", body_height);
}

StereoCamera::StereoCamera(const StereoCameraDef& def, const plant::ChassisDef& chassis, double ball_radius)
    : def_(def), chassis_(chassis), ball_radius_(ball_radius) {
  def.validate();
  const double front = chassis.footprint_offset + 0.5 * chassis.length;
  const double back = chassis.footprint_offset - 0.5 * chassis.length;
  const bool over_body = def.height > def.body_height;
  const bool off_body = def.mount.x() > front || def.mount.x() < back ||
                        std::abs(def.mount.y()) > 0.5 * chassis.width;
  if (!over_body && !off_body) throw ConfigError("camera.height", "the camera sits inside the robot's body");
}

Eigen::Vector3d StereoCamera::toCamera(const Eigen::Vector3d& body, bool left) const {
  const double s = std::sin(def_.pitch), c = std::cos(def_.pitch);
  const Eigen::Vector3d d = body - Eigen::Vector3d{def_.mount.x(), def_.mount.y(), def_.height};
  // Optical axis (c, 0, -s), image x = body -y, image y = axis × x (down and back).
  const Eigen::Vector3d mid{-d.y(), -s * d.x() - c * d.z(), c * d.x() - s * d.z()};
  return mid + Eigen::Vector3d{(left ? 0.5 : -0.5) * def_.baseline, 0.0, 0.0};
}

Eigen::Vector2d StereoCamera::project(const Eigen::Vector3d& cam) const {
  std::vector<Eigen::Vector2d> px;
  projectAll({{plant::kNoBall, cam, cam}}, true, px);
  return px.front();
}

void StereoCamera::projectAll(const std::vector<Candidate>& c, bool left,
                              std::vector<Eigen::Vector2d>& px) const {
  px.clear();
  if (c.empty()) return;
  std::vector<cv::Point3d> pts;
  pts.reserve(c.size());
  for (const Candidate& k : c) {
    const Eigen::Vector3d& p = left ? k.left : k.right;
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  const CameraIntrinsics& in = def_.intrinsics;
  const cv::Matx33d k(in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0);
  const cv::Vec3d zero(0.0, 0.0, 0.0);
  std::vector<cv::Point2d> out;
  cv::projectPoints(pts, zero, zero, k, in.distortion, out);
  for (const cv::Point2d& p : out) px.emplace_back(p.x, p.y);
}

bool StereoCamera::hiddenByBody(const Eigen::Vector3d& ball, bool left) const {
  const Eigen::Vector3d eye{def_.mount.x(), def_.mount.y() + (left ? 0.5 : -0.5) * def_.baseline, def_.height};
  const double hl = 0.5 * chassis_.length, hw = 0.5 * chassis_.width, off = chassis_.footprint_offset;
  const Eigen::Vector3d lo{off - hl, -hw, 0.0}, hi{off + hl, hw, def_.body_height};
  // Slab test: does the segment eye → ball pass through the body box?
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = ball - eye;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (eye[i] < lo[i] || eye[i] > hi[i]) return false;
      continue;
    }
    double a = (lo[i] - eye[i]) / d[i], b = (hi[i] - eye[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

void StereoCamera::findVisible(const plant::Truth& truth, std::vector<Candidate>& out) const {
  const Pose2& pose = truth.chassis.pose;
  // A generous cone around the image (either side of an off-centre principal point); the exact
  // test is on the projected pixel.
  const CameraIntrinsics& in = def_.intrinsics;
  const double tan_x = 1.3 * std::max(in.cx, in.width - in.cx) / in.fx;
  const double tan_y = 1.3 * std::max(in.cy, in.height - in.cy) / in.fy;
  auto inView = [&](const Eigen::Vector3d& p) {
    return p.z() > 0.05 && p.norm() <= def_.max_range && std::abs(p.x()) < tan_x * p.z() &&
           std::abs(p.y()) < tan_y * p.z();
  };
  std::vector<Candidate> near;
  for (const plant::FloorBall& b : truth.floor) {
    const Eigen::Vector2d xy = pose.toBody(b.position);
    const Eigen::Vector3d body{xy.x(), xy.y(), ball_radius_};
    Candidate c{b.id, toCamera(body, true), toCamera(body, false)};
    if (inView(c.left) && inView(c.right) && !hiddenByBody(body, true) && !hiddenByBody(body, false))
      near.push_back(c);
  }
  // A ball is hidden when its centre lies behind a nearer ball's disc, in either image.
  struct View {
    Eigen::Vector3d dir;  // unit line of sight
    double dist;          // m
    double cos_disc;      // cosine of the ball's angular radius
  };
  auto view = [&](const Eigen::Vector3d& p) {
    const double d = p.norm(), s = std::min(1.0, ball_radius_ / d);
    return View{p / d, d, std::sqrt(1.0 - s * s)};
  };
  std::vector<std::pair<View, View>> views;
  views.reserve(near.size());
  for (const Candidate& c : near) views.emplace_back(view(c.left), view(c.right));
  std::vector<std::size_t> by_distance(near.size());
  for (std::size_t i = 0; i < near.size(); ++i) by_distance[i] = i;
  std::sort(by_distance.begin(), by_distance.end(),
            [&](std::size_t a, std::size_t b) { return views[a].first.dist < views[b].first.dist; });
  auto hides = [](const View& front, const View& back) {
    return front.dist < back.dist && front.dir.dot(back.dir) > front.cos_disc;
  };
  std::vector<bool> hidden(near.size(), false);
  for (std::size_t i = 0; i < by_distance.size(); ++i) {
    const auto& [bl, br] = views[by_distance[i]];
    for (std::size_t j = 0; j < i && !hidden[by_distance[i]]; ++j) {
      const auto& [fl, fr] = views[by_distance[j]];
      hidden[by_distance[i]] = hides(fl, bl) || hides(fr, br);
    }
  }
  for (std::size_t i = 0; i < near.size(); ++i)
    if (!hidden[i]) out.push_back(near[i]);
}

void StereoCamera::addGhosts(Rng& rng, std::vector<CameraDetection>& out) const {
  // Poisson count by exponential inter-arrival times within one frame.
  const CameraIntrinsics& in = def_.intrinsics;
  double clock = def_.ghost_rate > 0.0 ? rng.exponential(def_.ghost_rate) : 2.0;
  for (; clock < 1.0; clock += rng.exponential(def_.ghost_rate)) {
    const double depth = rng.uniform(0.3, def_.max_range);
    const double disparity = in.fx * def_.baseline / depth;
    CameraDetection g;
    g.u_left = rng.uniform(disparity, in.width);
    g.v_left = rng.uniform(in.cy, in.height);  // ghosts come from floor clutter, low in the image
    g.u_right = g.u_left - disparity;
    g.v_right = g.v_left;
    g.radius_px = in.fx * ball_radius_ / depth;
    g.confidence = rng.uniform(0.2, 0.6);
    out.push_back(g);
  }
}

bool StereoCamera::inImage(const Eigen::Vector2d& px) const {
  const CameraIntrinsics& in = def_.intrinsics;
  return px.x() >= 0.0 && px.x() < in.width && px.y() >= 0.0 && px.y() < in.height;
}

// Clutter (a scrap of paper, a bottle cap) looks like a ball lying on the floor: unlike a ghost it
// is consistent in both images, so a ground-plane gate passes it, and only its never recurring at
// one place tells it from a ball. Drawn only when clutter_rate > 0, so other runs keep their noise.
bool StereoCamera::floorBlob(const Eigen::Vector2d& body, double confidence, CameraDetection& out) const {
  const Eigen::Vector3d b{body.x(), body.y(), ball_radius_};
  const Eigen::Vector3d l = toCamera(b, true), r = toCamera(b, false);
  if (l.z() < 0.05 || l.norm() > def_.max_range) return false;
  const Eigen::Vector2d pl = project(l), pr = project(r);
  if (!inImage(pl) || !inImage(pr)) return false;
  out = CameraDetection{};
  out.u_left = pl.x();
  out.v_left = pl.y();
  out.u_right = pr.x();
  out.v_right = pr.y();
  out.radius_px = def_.intrinsics.fx * ball_radius_ / l.norm();
  out.confidence = confidence;
  return true;
}

void StereoCamera::addClutter(Rng& rng, std::vector<CameraDetection>& out) const {
  if (def_.clutter_rate <= 0.0) return;
  for (double clock = rng.exponential(def_.clutter_rate); clock < 1.0; clock += rng.exponential(def_.clutter_rate)) {
    const double x = def_.mount.x() + rng.uniform(0.5, def_.max_range), y = rng.uniform(-1.0, 1.0) * x;
    CameraDetection c;
    if (!floorBlob({x, y}, 0.0, c)) continue;
    c.confidence = rng.uniform(0.3, 0.8);  // drawn for a blob in view only
    out.push_back(c);
  }
}

// New glints start at a random floor point in view; each is seen at its world place for
// glint_frames frames (as long as it stays in view), then never again.
void StereoCamera::addGlints(const Pose2& pose, Rng& rng, std::vector<CameraDetection>& out) {
  if (def_.glint_rate <= 0.0) return;  // no draws: a camera without glints keeps its stream
  for (double clock = rng.exponential(def_.glint_rate); clock < 1.0; clock += rng.exponential(def_.glint_rate)) {
    const double x = def_.mount.x() + rng.uniform(0.5, def_.max_range), y = rng.uniform(-1.0, 1.0) * x;
    glints_.push_back({pose.toWorld({x, y}), def_.glint_frames, rng.uniform(0.3, 0.8)});
  }
  for (Glint& g : glints_) {
    CameraDetection c;
    if (floorBlob(pose.toBody(g.at), g.confidence, c)) out.push_back(c);
    --g.frames_left;
  }
  std::erase_if(glints_, [](const Glint& g) { return g.frames_left <= 0; });
}

CameraFrame StereoCamera::sample(const plant::Truth& truth, SimTime t, Rng& rng) {
  std::vector<Candidate> visible;
  findVisible(truth, visible);
  std::vector<Eigen::Vector2d> left_px, right_px;
  projectAll(visible, true, left_px);
  projectAll(visible, false, right_px);

  CameraFrame frame{{t, t + def_.rate.latency, seq_++}, {}};
  const CameraIntrinsics& in = def_.intrinsics;
  for (std::size_t i = 0; i < visible.size(); ++i) {
    if (!inImage(left_px[i]) || !inImage(right_px[i])) continue;
    const double range = visible[i].left.norm() / def_.max_range;  // 0 … 1
    // A fixed number of draws per ball in view, so one ball's outcome never shifts another's noise.
    const bool missed = rng.bernoulli(def_.miss_near + (def_.miss_far - def_.miss_near) * range * range);
    CameraDetection d;
    d.u_left = left_px[i].x() + def_.pixel_noise * rng.normal();
    d.v_left = left_px[i].y() + def_.pixel_noise * rng.normal();
    d.u_right = right_px[i].x() + def_.pixel_noise * rng.normal();
    d.v_right = right_px[i].y() + def_.pixel_noise * rng.normal();
    d.radius_px = in.fx * ball_radius_ / visible[i].left.norm();
    d.confidence = std::clamp(1.0 - 0.6 * range * range + 0.05 * rng.normal(), 0.05, 1.0);
    d.truth_id = visible[i].id;
    if (!missed) frame.detections.push_back(d);
  }
  addGhosts(rng, frame.detections);
  addClutter(rng, frame.detections);
  addGlints(truth.chassis.pose, rng, frame.detections);
  std::stable_sort(frame.detections.begin(), frame.detections.end(),
                   [](const CameraDetection& a, const CameraDetection& b) { return a.confidence > b.confidence; });
  if (frame.detections.size() > static_cast<std::size_t>(def_.max_detections))
    frame.detections.resize(static_cast<std::size_t>(def_.max_detections));
  return frame;
}

}  // namespace hil::sensors
