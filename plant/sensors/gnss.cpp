#include "plant/sensors/gnss.hpp"

#include <algorithm>
#include <cmath>

namespace hil::sensors {

void GnssDef::validate(const std::string& at) const {
  const Validator v(at);
  rate.validate(v.path("rate"));
  v.check(std::abs(origin.lat_deg) < 89.0, "origin.lat_deg", "must be in (-89, 89)", origin.lat_deg);
  v.check(std::abs(origin.lon_deg) <= 180.0, "origin.lon_deg", "must be in [-180, 180]", origin.lon_deg);
  v.check(std::isfinite(origin.height), "origin.height", "must be finite");
  v.check(noise >= 0.0, "noise", "must be >= 0", noise);
  v.check(bias_sigma >= 0.0, "bias_sigma", "must be >= 0", bias_sigma);
  v.check(bias_tau > 0.0, "bias_tau", "must be > 0", bias_tau);
  v.check(vertical_noise >= 0.0, "vertical_noise", "must be >= 0", vertical_noise);
  v.check(antenna_offset.allFinite(), "antenna_offset", "must be finite");
  v.check(satellites >= 0 && satellites <= 64, "satellites", "must be in [0, 64]", satellites);
  v.check(hdop > 0.0, "hdop", "must be > 0", hdop);
  for (const std::string& n : nmea_sentences)
    v.check(std::find(std::begin(kNmeaSentenceNames), std::end(kNmeaSentenceNames), n) != std::end(kNmeaSentenceNames),
            "nmea_sentences", "each must be GGA, RMC or VTG", n);
  v.check(nmea_port.empty() || !nmea_sentences.empty(), "nmea_sentences", "must name at least one sentence when nmea_port is set");
  v.check(nmea_baud > 0, "nmea_baud", "must be > 0", nmea_baud);
  v.check(!nmea_only || !nmea_port.empty(), "nmea_only", "needs an nmea_port to send the GNSS on");
  v.check(nmea_velocity_noise >= 0.0, "nmea_velocity_noise", "must be >= 0", nmea_velocity_noise);
}

Gnss::Gnss(const GnssDef& def)
    : def_(def),
      plane_(def.origin),
      bias_east_(def.bias_sigma, def.bias_tau),
      bias_north_(def.bias_sigma, def.bias_tau),
      satellites_(def.satellites) {
  def.validate();
}

GnssFix Gnss::sample(const plant::Truth& truth, SimTime t, Rng& rng) {
  if (!started_) {
    bias_east_.start(rng);
    bias_north_.start(rng);
    started_ = true;
  } else {
    const double dt = (t - last_).toSeconds();
    bias_east_.step(dt, rng);
    bias_north_.step(dt, rng);
  }
  last_ = t;

  const Eigen::Vector2d antenna = truth.chassis.pose.toWorld(def_.antenna_offset);
  const Eigen::Vector3d enu{antenna.x() + bias_east_.value() + def_.noise * rng.normal(),
                            antenna.y() + bias_north_.value() + def_.noise * rng.normal(),
                            def_.vertical_noise * rng.normal()};
  // Satellites come and go: a bounded random walk about the nominal count.
  const double step = rng.uniform();
  if (step < 0.02) satellites_ = std::max(def_.satellites - 3, satellites_ - 1);
  if (step > 0.98) satellites_ = std::min(def_.satellites + 3, satellites_ + 1);
  const int sats = def_.quality == FixQuality::NoFix ? 0 : satellites_;
  return {{t, t + def_.rate.latency, seq_++}, plane_.toGeodetic(enu), def_.quality, sats,
          def_.hdop * def_.satellites / std::max(1, sats)};
}

}  // namespace hil::sensors
