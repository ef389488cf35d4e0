#include "plant/sensors/imu.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hil::sensors {

void ImuDef::validate(const std::string& at) const {
  const Validator v(at);
  rate.validate(v.path("rate"));
  using Field = std::pair<const char*, double>;
  for (const auto& [name, x] : {Field{"accel_noise", accel_noise}, Field{"accel_bias_sigma", accel_bias_sigma},
                                Field{"gyro_noise", gyro_noise}, Field{"gyro_bias_sigma", gyro_bias_sigma},
                                Field{"heading_noise", heading_noise}})
    v.check(x >= 0.0, name, "must be >= 0", x);
  v.check(accel_bias_tau > 0.0, "accel_bias_tau", "must be > 0", accel_bias_tau);
  v.check(gyro_bias_tau > 0.0, "gyro_bias_tau", "must be > 0", gyro_bias_tau);
  v.check(accel_range > kStandardGravity, "accel_range", "must exceed 1 g (it measures gravity)", accel_range);
  v.check(gyro_range > 0.0, "gyro_range", "must be > 0", gyro_range);
  v.check(std::isfinite(heading_bias), "heading_bias", "must be finite");
  v.check(std::abs(declination) < kPi, "declination", "must be in (-π, π)", declination);
}

double magneticHeading(double enu_yaw, double declination) {
  double h = std::fmod(0.5 * kPi - enu_yaw - declination, 2.0 * kPi);
  if (h < 0.0) h += 2.0 * kPi;
  return h >= 2.0 * kPi ? 0.0 : h;  // -tiny + 2π rounds to 2π
}

Imu::Imu(const ImuDef& def)
    : def_(def),
      accel_bias_{{def.accel_bias_sigma, def.accel_bias_tau}, {def.accel_bias_sigma, def.accel_bias_tau},
                  {def.accel_bias_sigma, def.accel_bias_tau}},
      gyro_bias_{{def.gyro_bias_sigma, def.gyro_bias_tau}, {def.gyro_bias_sigma, def.gyro_bias_tau},
                 {def.gyro_bias_sigma, def.gyro_bias_tau}} {
  def.validate();
}

ImuSample Imu::sample(const plant::Truth& truth, SimTime t, Rng& rng) {
  if (!started_) {
    for (auto& b : accel_bias_) b.start(rng);
    for (auto& b : gyro_bias_) b.start(rng);
    started_ = true;
  } else {
    const double dt = (t - last_).toSeconds();
    for (auto& b : accel_bias_) b.step(dt, rng);
    for (auto& b : gyro_bias_) b.step(dt, rng);
  }
  last_ = t;

  const plant::ChassisTruth& c = truth.chassis;
  const Eigen::Vector3d specific_force{c.accel_body.x(), c.accel_body.y(), kStandardGravity};
  const Eigen::Vector3d rate{0.0, 0.0, c.yaw_rate};
  ImuSample s;
  s.stamp = {t, t + def_.rate.latency, seq_++};
  for (int i = 0; i < 3; ++i) {
    const double a = specific_force[i] + accel_bias_[i].value() + def_.accel_noise * rng.normal();
    const double g = rate[i] + gyro_bias_[i].value() + def_.gyro_noise * rng.normal();
    s.accel[i] = std::clamp(a, -def_.accel_range, def_.accel_range);
    s.gyro[i] = std::clamp(g, -def_.gyro_range, def_.gyro_range);
  }
  const double noisy_yaw = c.pose.heading - def_.heading_bias - def_.heading_noise * rng.normal();
  s.heading = magneticHeading(noisy_yaw, def_.declination);
  return s;
}

}  // namespace hil::sensors
