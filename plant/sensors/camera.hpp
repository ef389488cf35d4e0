#pragma once
// The robot's binocular camera and its ball detector: two pinhole cameras with lens distortion
// (projected with OpenCV) on a stereo baseline, mounted on the chassis at a height and a
// downward pitch. Each frame lists the balls seen in both images — inside the field of view,
// in range, not hidden behind another ball or the robot's own body — as pixel centres in both
// images, apparent radius and confidence, with pixel noise, misses that grow with distance,
// ghost detections, floor clutter, glints (a reflection on the floor that looks like a ball from
// a few frames' worth of viewpoints) and a cap on detections per frame.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/random.hpp"
#include "common/units.hpp"
#include "plant/chassis.hpp"
#include "plant/sensors/sample_stamp.hpp"
#include "plant/sensors/schedule.hpp"
#include "plant/truth.hpp"

namespace hil::sensors {

struct CameraIntrinsics {
  int width = 640;    // px
  int height = 480;   // px
  double fx = 457.0;  // px: a 70° horizontal field of view at 640 px (a common USB stereo module)
  double fy = 457.0;  // px
  double cx = 320.0;  // px
  double cy = 240.0;  // px
  std::array<double, 5> distortion{-0.10, 0.01, 0.0, 0.0, 0.0};  // k1 k2 p1 p2 k3, mild barrel

  // Half the horizontal field of view (the paper's θ_max).
  double halfFovX() const;
};

struct StereoCameraDef {
  RateDef rate{.rate_hz = 30.0, .latency = SimTime::ms(50)};  // 30 fps; exposure → detections on the bus
  CameraIntrinsics intrinsics;
  double baseline = 0.06;             // m between the optical centres
  Eigen::Vector2d mount{0.18, 0.0};   // m, midpoint of the two cameras in the body frame
  double height = 0.25;               // m, optical centres above the floor
  double pitch = degToRad(25.0);      // rad, tilted down from the horizontal
  double max_range = 5.0;             // m, beyond it a 40 mm ball is under ~4 px and not detected
  double pixel_noise = 0.5;           // px, standard deviation of each detected centre coordinate
  double miss_near = 0.02;            // miss probability of a ball next to the robot
  double miss_far = 0.5;              // ... at max_range (quadratic in between)
  double ghost_rate = 0.05;           // false detections per frame (Poisson mean)
  double clutter_rate = 0.0;          // ball-like floor clutter per frame (Poisson mean), never twice at one place
  double glint_rate = 0.0;            // new glints per frame (Poisson mean): a ball-like reflection at one floor point
  int glint_frames = 2;               // consecutive frames each glint is seen in, at its place
  int max_detections = 16;            // the detector reports the most confident ones
  double body_height = 0.20;          // m, the robot's body (its footprint up to here) hides what is behind it

  // The keys of `sensors.camera` (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    rate.describe(a);
    a.field("pixel_noise", pixel_noise, "px", "standard deviation of each detected centre coordinate");
    a.field("max_range", max_range, "m", "beyond it a ball is not detected");
    a.field("miss_near", miss_near, "", "miss probability of a ball next to the robot");
    a.field("miss_far", miss_far, "", "… at max_range (quadratic in between)");
    a.field("ghost_rate", ghost_rate, "1/frame", "false detections per frame (Poisson mean)");
    a.field("clutter_rate", clutter_rate, "1/frame",
            "ball-like floor clutter per frame (Poisson mean): consistent in both images, never twice at one place");
    a.field("glint_rate", glint_rate, "1/frame",
            "new glints per frame (Poisson mean): a reflection at one floor point, seen like a ball for glint_frames frames");
    a.field("glint_frames", glint_frames, "", "consecutive frames each glint is seen in, at its place on the floor");
    a.field("max_detections", max_detections, "", "per frame, the most confident ones");
  }

  void validate(const std::string& at = "camera") const;
};

struct CameraDetection {
  double u_left = 0.0, v_left = 0.0;    // px, ball centre in the left image
  double u_right = 0.0, v_right = 0.0;  // px, in the right image
  double radius_px = 0.0;               // px, apparent radius in the left image
  double confidence = 0.0;              // [0, 1]
  plant::BallId truth_id = plant::kNoBall;  // ground truth for evaluation; kNoBall for a ghost
};

struct CameraFrame {
  SampleStamp stamp;  // stamp.seq is the frame counter
  std::vector<CameraDetection> detections;
};

// The paper's eq. 3: bearing of a point x pixels off the image centre line, for a camera whose
// half field of view θ_max spans x_max pixels: θ = atan(x · tan θ_max / x_max).
inline double paperBearing(double x, double theta_max, double x_max) {
  return std::atan(x * std::tan(theta_max) / x_max);
}

class StereoCamera {
 public:
  StereoCamera(const StereoCameraDef& def, const plant::ChassisDef& chassis, double ball_radius);
  CameraFrame sample(const plant::Truth& truth, SimTime t, Rng& rng);

  // A body-frame point (x forward, y left, z up) in the left (or right) camera's OpenCV frame
  // (x right, y down, z forward).
  Eigen::Vector3d toCamera(const Eigen::Vector3d& body, bool left) const;
  // Distorted pixel of a camera-frame point, through cv::projectPoints.
  Eigen::Vector2d project(const Eigen::Vector3d& cam) const;
  const StereoCameraDef& def() const { return def_; }

 private:
  struct Candidate {
    plant::BallId id;
    Eigen::Vector3d left, right;  // camera-frame centres
  };
  void findVisible(const plant::Truth& truth, std::vector<Candidate>& out) const;
  bool hiddenByBody(const Eigen::Vector3d& ball_body, bool left) const;
  void projectAll(const std::vector<Candidate>& c, bool left, std::vector<Eigen::Vector2d>& px) const;
  void addGhosts(Rng& rng, std::vector<CameraDetection>& out) const;
  void addClutter(Rng& rng, std::vector<CameraDetection>& out) const;
  void addGlints(const Pose2& pose, Rng& rng, std::vector<CameraDetection>& out);
  // A ball-like blob on the floor at a body-frame point (x forward, y left), as both images
  // show it; false when it is out of range or out of either image.
  bool floorBlob(const Eigen::Vector2d& body, double confidence, CameraDetection& out) const;
  bool inImage(const Eigen::Vector2d& px) const;

  StereoCameraDef def_;
  plant::ChassisDef chassis_;
  double ball_radius_;
  std::uint32_t seq_ = 0;
  struct Glint {
    Eigen::Vector2d at;  // m, world frame
    int frames_left;
    double confidence;
  };
  std::vector<Glint> glints_;  // those still to be seen
};

}  // namespace hil::sensors
