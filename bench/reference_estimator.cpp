// The reference estimator's filter: prediction in steps of at most kMaxStep, then one
// measurement update per decoded sensor frame, each with its own noise from the sensor's
// definition (see reference_estimator.hpp for the state).
#include "bench/reference_estimator.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "common/units.hpp"

namespace hil::bench {
namespace {

constexpr double kMaxStep = 0.005;        // s, the prediction's largest Euler step (the IMU's period)
// Process noise, as spectral densities (variance growth per second):
constexpr double kSpeedWalk = 0.05;       // (m/s)²/s: accelerometer bias, tilt and slip on top of its input
constexpr double kTurnWalk = 4.0;         // (rad/s)²/s: the chassis turns up to a few rad/s²
constexpr double kPositionWalk = 1e-4;    // m²/s: wheel slip and the unicycle approximation
constexpr double kHeadingWalk = 1e-6;     // rad²/s
// Wheel slip, a Gauss–Markov process: near zero on a clear floor (a small spread, or the slip
// state would soak up the GNSS noise), fading back to zero when nothing says otherwise.
constexpr double kSlipSigma = 0.02;       // m/s
constexpr double kSlipTau = 30.0;         // s
// Measurement floors besides the encoders' quantisation: the wheels slip a little on the floor.
constexpr double kEncoderSpeedFloor = 0.01;  // m/s
constexpr double kEncoderTurnFloor = 0.02;   // rad/s
constexpr double kGyroResolution = 0.0002;   // rad/s, IMU_GYRO's scale in robot.dbc
constexpr double kGyroSaturated = 0.99;      // × the gyro's range: a clipped reading says only "fast"
// Wheels spinning against a wall count motion that is not there. An encoder speed this improbable
// against the accelerometer's account (normalised innovation squared, 1 degree of freedom:
// p = 0.001) is slip, not motion: the slip state is opened by that much, so the reading moves the
// slip rather than the speed, and the GNSS fixes then tell which it was.
constexpr double kSlipGate = 10.8;
// The filter starts with these spreads on what a fix and a heading do not give.
constexpr double kStartSpeedSigma = 0.05;  // m/s (the robot stands at boot)
constexpr double kStartTurnSigma = 0.05;   // rad/s
constexpr double kStartBiasFactor = 2.0;   // × the gyro bias's spread

// An encoder counter's increment, modulo 2^32 as the hardware counter wraps.
std::int64_t countDelta(std::int64_t now, std::int64_t before) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(now) - static_cast<std::uint32_t>(before));
}

}  // namespace

ReferenceSensors ReferenceSensors::from(const plant::PlantDef& plant, const sensors::SensorSuiteDef& suite) {
  ReferenceSensors s;
  s.gnss_origin = suite.gnss.origin;
  s.gnss_sigma = std::hypot(suite.gnss.noise, suite.gnss.bias_sigma);
  s.gnss_latency = suite.gnss.rate.latency;
  s.gnss_antenna = suite.gnss.antenna_offset;
  s.heading_sigma = std::hypot(suite.imu.heading_noise, suite.imu.heading_bias);
  s.declination = suite.imu.declination;
  s.gyro_sigma = std::hypot(suite.imu.gyro_noise, kGyroResolution / std::sqrt(12.0));
  s.gyro_bias_sigma = suite.imu.gyro_bias_sigma;
  s.gyro_bias_tau = suite.imu.gyro_bias_tau;
  s.gyro_range = suite.imu.gyro_range;
  s.metres_per_count = 2.0 * kPi * plant.chassis.wheel_radius / suite.encoders.counts_per_rev;
  s.track_width = plant.chassis.track_width;
  return s;
}

ReferenceEstimator::ReferenceEstimator(const ReferenceSensors& sensors, const fwif::Catalogue& catalogue)
    : s_(sensors), catalogue_(catalogue), plane_(sensors.gnss_origin), gnss_height_(sensors.gnss_origin.height) {}

Pose2 ReferenceEstimator::pose() const { return {{x_(kX), x_(kY)}, wrapAngle(x_(kPsi))}; }

void ReferenceEstimator::observe(SimTime t, std::span<const fwif::TimedFrame> to_firmware) {
  for (const fwif::TimedFrame& in : to_firmware) {
    predict(in.at);
    fwif::Group g;
    fwif::GroupValues v;
    if (catalogue_.decode(in.frame, g, v) != fwif::DecodeStatus::Ok) continue;  // a corrupted frame: the firmware lost it too
    if (g == fwif::views::Encoders::kGroup) {
      const auto e = fwif::views::Encoders::from(v);
      onEncoders(in.at, e.left_counts, e.right_counts);
    } else if (g == fwif::views::ImuAccel::kGroup) {
      accel_forward_ = fwif::views::ImuAccel::from(v).x;
    } else if (g == fwif::views::ImuGyro::kGroup) {
      if (!started_) continue;
      const double z = fwif::views::ImuGyro::from(v).z;
      if (std::fabs(z) >= kGyroSaturated * s_.gyro_range) continue;
      Eigen::Matrix<double, 1, kN> h = Eigen::Matrix<double, 1, kN>::Zero();
      h(kW) = 1.0;
      h(kB) = 1.0;
      update<1>(h, Eigen::Matrix<double, 1, 1>{z - x_(kW) - x_(kB)}, Eigen::Matrix<double, 1, 1>{s_.gyro_sigma * s_.gyro_sigma});
    } else if (g == fwif::views::ImuHeading::kGroup) {
      onHeading(fwif::views::ImuHeading::from(v).heading);
    } else if (g == fwif::views::GnssStatus::kGroup) {
      const auto st = fwif::views::GnssStatus::from(v);
      gnss_valid_ = st.quality != fwif::views::GnssStatus::Quality::NoFix;
      gnss_height_ = st.height;
    } else if (g == fwif::views::GnssFix::kGroup) {
      const auto fix = fwif::views::GnssFix::from(v);
      if (gnss_valid_) onGnss(fix.latitude, fix.longitude);
    }
  }
  predict(t);
}

void ReferenceEstimator::predict(SimTime t) {
  if (!started_) {
    t_ = t;
    return;
  }
  double left = (t - t_).toSeconds();
  t_ = t;
  while (left > 0.0) {
    const double dt = std::min(left, kMaxStep);
    left -= dt;
    const double c = std::cos(x_(kPsi)), s = std::sin(x_(kPsi)), v = x_(kV);
    Mat f = Mat::Identity();
    f(kX, kPsi) = -v * s * dt;
    f(kX, kV) = c * dt;
    f(kY, kPsi) = v * c * dt;
    f(kY, kV) = s * dt;
    f(kPsi, kW) = dt;
    x_(kX) += v * c * dt;
    x_(kY) += v * s * dt;
    x_(kPsi) = wrapAngle(x_(kPsi) + x_(kW) * dt);
    x_(kV) += accel_forward_ * dt;
    const double fade = std::exp(-dt / kSlipTau);
    f(kSlip, kSlip) = fade;
    x_(kSlip) *= fade;
    Vec q;  // the bias's and the slip's Gauss–Markov drives last
    q << kPositionWalk, kPositionWalk, kHeadingWalk, kSpeedWalk, kTurnWalk,
        2.0 * s_.gyro_bias_sigma * s_.gyro_bias_sigma / s_.gyro_bias_tau, 2.0 * kSlipSigma * kSlipSigma / kSlipTau;
    p_ = f * p_ * f.transpose();
    p_.diagonal() += q * dt;
  }
}

template <int M>
void ReferenceEstimator::update(const Eigen::Matrix<double, M, kN>& h, const Eigen::Matrix<double, M, 1>& innovation,
                                const Eigen::Matrix<double, M, M>& r) {
  const Eigen::Matrix<double, M, M> s = h * p_ * h.transpose() + r;
  const Eigen::Matrix<double, kN, M> k = p_ * h.transpose() * s.inverse();
  x_ += k * innovation;
  x_(kPsi) = wrapAngle(x_(kPsi));
  const Mat a = Mat::Identity() - k * h;
  p_ = a * p_ * a.transpose() + k * r * k.transpose();  // Joseph form: stays symmetric and positive
}

void ReferenceEstimator::onEncoders(SimTime t, double left_counts, double right_counts) {
  const Counts now{t, std::llround(left_counts), std::llround(right_counts)};
  const std::optional<Counts> before = counts_;
  counts_ = now;
  if (!before || !started_) return;
  const double dt = (now.t - before->t).toSeconds();
  if (dt <= 0.0) return;
  const double dl = static_cast<double>(countDelta(now.left, before->left)) * s_.metres_per_count;
  const double dr = static_cast<double>(countDelta(now.right, before->right)) * s_.metres_per_count;
  // Each increment is two quantised readings apart: variance 2/12 count² per wheel.
  const double q = s_.metres_per_count / dt;
  const double r_speed = q * q / 12.0 + kEncoderSpeedFloor * kEncoderSpeedFloor;
  const double r_turn = q * q / (3.0 * s_.track_width * s_.track_width) + kEncoderTurnFloor * kEncoderTurnFloor;
  Eigen::Matrix<double, 2, kN> h = Eigen::Matrix<double, 2, kN>::Zero();
  h(0, kV) = 1.0;
  h(0, kSlip) = 1.0;
  h(1, kW) = 1.0;
  const Eigen::Vector2d z{0.5 * (dl + dr) / dt, (dr - dl) / (s_.track_width * dt)};
  const Eigen::Vector2d predicted{x_(kV) + x_(kSlip), x_(kW)};
  const double speed_innovation = z(0) - predicted(0);
  const double speed_variance = p_(kV, kV) + p_(kSlip, kSlip) + 2.0 * p_(kV, kSlip) + r_speed;
  if (speed_innovation * speed_innovation > kSlipGate * speed_variance)
    p_(kSlip, kSlip) += speed_innovation * speed_innovation;
  update<2>(h, z - predicted, Eigen::Vector2d{r_speed, r_turn}.asDiagonal().toDenseMatrix());
}

void ReferenceEstimator::onHeading(double magnetic_heading) {
  const double yaw = wrapAngle(0.5 * kPi - magnetic_heading - s_.declination);  // compass → ENU
  if (!started_) {
    first_heading_ = yaw;
    if (first_fix_) start(*first_fix_, yaw);
    return;
  }
  Eigen::Matrix<double, 1, kN> h = Eigen::Matrix<double, 1, kN>::Zero();
  h(kPsi) = 1.0;
  update<1>(h, Eigen::Matrix<double, 1, 1>{wrapAngle(yaw - x_(kPsi))},
            Eigen::Matrix<double, 1, 1>{s_.heading_sigma * s_.heading_sigma});
}

void ReferenceEstimator::onGnss(double lat_deg, double lon_deg) {
  const Eigen::Vector3d enu = plane_.toEnu({lat_deg, lon_deg, gnss_height_});
  const Eigen::Vector2d z = enu.head<2>();
  if (!started_) {
    first_fix_ = z - Pose2{{0.0, 0.0}, first_heading_.value_or(0.0)}.toWorld(s_.gnss_antenna);
    if (first_heading_) start(*first_fix_, *first_heading_);
    return;
  }
  // The fix shows the antenna where it was gnss_latency ago: the state carried back that far.
  const double c = std::cos(x_(kPsi)), s = std::sin(x_(kPsi)), v = x_(kV), lag = s_.gnss_latency.toSeconds();
  const Eigen::Vector2d a = s_.gnss_antenna;
  const Eigen::Vector2d predicted{x_(kX) + c * a.x() - s * a.y() - lag * v * c,
                                  x_(kY) + s * a.x() + c * a.y() - lag * v * s};
  Eigen::Matrix<double, 2, kN> h = Eigen::Matrix<double, 2, kN>::Zero();
  h(0, kX) = 1.0;
  h(1, kY) = 1.0;
  h(0, kPsi) = -s * a.x() - c * a.y() + lag * v * s;
  h(1, kPsi) = c * a.x() - s * a.y() - lag * v * c;
  h(0, kV) = -lag * c;
  h(1, kV) = -lag * s;
  const double r = s_.gnss_sigma * s_.gnss_sigma;
  update<2>(h, z - predicted, Eigen::Vector2d{r, r}.asDiagonal().toDenseMatrix());
}

void ReferenceEstimator::start(const Eigen::Vector2d& position, double heading) {
  started_ = true;
  x_ = Vec::Zero();
  x_(kX) = position.x();
  x_(kY) = position.y();
  x_(kPsi) = heading;
  const double g = s_.gnss_sigma * s_.gnss_sigma, b = kStartBiasFactor * s_.gyro_bias_sigma;
  Vec d;
  d << g, g, s_.heading_sigma * s_.heading_sigma, kStartSpeedSigma * kStartSpeedSigma, kStartTurnSigma * kStartTurnSigma, b * b,
      kStartSpeedSigma * kStartSpeedSigma;  // standing at boot: no slip yet either
  p_ = d.asDiagonal();
}

}  // namespace hil::bench
