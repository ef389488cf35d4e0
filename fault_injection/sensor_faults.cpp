#include "fault_injection/sensor_faults.hpp"

#include <algorithm>
#include <cmath>

#include "common/units.hpp"

namespace hil::faults {
namespace {

constexpr double kMetresPerDegree = 111320.0;  // for perturbing fixes by metres: exact enough

Target targetOf(const sensors::SensorSample& s) {
  struct V {
    Target operator()(const sensors::CameraFrame&) const { return Target::Camera; }
    Target operator()(const sensors::GnssFix&) const { return Target::Gnss; }
    Target operator()(const sensors::EncoderSample&) const { return Target::Encoders; }
    Target operator()(const sensors::ImuSample&) const { return Target::Imu; }
    Target operator()(const sensors::LaserSample& l) const {
      return l.which == sensors::TrackLaser::Start ? Target::StartLaser : Target::EndLaser;
    }
  };
  return std::visit(V{}, s);
}

sensors::SampleStamp& stampRef(sensors::SensorSample& s) {
  return std::visit([](auto& x) -> sensors::SampleStamp& { return x.stamp; }, s);
}

// Adds `v` in the stream's unit (GNSS: metres north, plus `east` metres east) and, with a
// random stream, white noise of σ `sigma`.
void offset(sensors::SensorSample& s, double v, double east, Rng* noise_rng, double sigma) {
  struct V {
    double v, east;
    Rng* rng;
    double sigma;
    double n() const { return rng ? rng->normal(0.0, sigma) : 0.0; }
    void operator()(sensors::CameraFrame& f) const {
      for (sensors::CameraDetection& d : f.detections) {
        d.u_left += n(), d.v_left += n(), d.u_right += n(), d.v_right += n();
      }
    }
    void operator()(sensors::GnssFix& g) const {
      const double north = v + n(), e = east + n();
      g.position.lat_deg += north / kMetresPerDegree;
      g.position.lon_deg += e / (kMetresPerDegree * std::cos(degToRad(g.position.lat_deg)));
    }
    void operator()(sensors::EncoderSample& e) const {
      const auto d = static_cast<std::int64_t>(std::llround(v + n()));
      e.left = static_cast<std::int32_t>(static_cast<std::uint32_t>(e.left) + static_cast<std::uint32_t>(d));
      e.right = static_cast<std::int32_t>(static_cast<std::uint32_t>(e.right) + static_cast<std::uint32_t>(d));
    }
    void operator()(sensors::ImuSample& i) const { i.gyro.z() += v + n(); }
    void operator()(sensors::LaserSample& l) const { l.range = std::max(0.0, l.range + v + n()); }
  };
  std::visit(V{v, east, noise_rng, sigma}, s);
}

void garbage(sensors::SensorSample& s, Rng& rng) {
  struct V {
    Rng& rng;
    void operator()(sensors::CameraFrame&) const {}
    void operator()(sensors::GnssFix& g) const {
      g.position.lat_deg += rng.uniform(-100.0, 100.0) / kMetresPerDegree;
      g.position.lon_deg += rng.uniform(-100.0, 100.0) / kMetresPerDegree;
    }
    void operator()(sensors::EncoderSample& e) const {
      e.left = static_cast<std::int32_t>(static_cast<std::uint32_t>(rng.below(1ULL << 32)));
      e.right = static_cast<std::int32_t>(static_cast<std::uint32_t>(rng.below(1ULL << 32)));
    }
    void operator()(sensors::ImuSample& i) const {
      i.gyro.z() = rng.uniform(-4.0, 4.0);
      i.accel.x() = rng.uniform(-19.0, 19.0);
      i.accel.y() = rng.uniform(-19.0, 19.0);
    }
    void operator()(sensors::LaserSample& l) const { l.range = rng.uniform(0.0, 1.2); }
  };
  std::visit(V{rng}, s);
}

void ghosts(ActiveFault& f, sensors::CameraFrame& frame) {
  for (int k = 0; k < static_cast<int>(std::lround(f.def.magnitude)); ++k) {
    sensors::CameraDetection g;
    g.u_left = f.rng.uniform(40.0, 640.0);
    g.v_left = g.v_right = f.rng.uniform(240.0, 480.0);
    g.u_right = g.u_left - f.rng.uniform(5.0, 40.0);
    g.radius_px = f.rng.uniform(2.0, 10.0);
    g.confidence = f.rng.uniform(0.3, 0.9);
    frame.detections.push_back(g);
  }
}

// Wrapping difference of two cumulative 32-bit counts.
std::int32_t countsSince(std::int32_t now, std::int32_t before) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(now) - static_cast<std::uint32_t>(before));
}

std::int32_t minus(std::int32_t counts, std::int64_t withheld) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(counts) - static_cast<std::uint32_t>(withheld));
}

// Slip: the counts lost while the window is open stay lost after it.
void slip(ActiveFault& f, sensors::EncoderSample& e) {
  if (f.last_encoders && f.active) {
    f.slip_left += std::llround(f.def.magnitude * static_cast<double>(countsSince(e.left, f.last_encoders->left)));
    f.slip_right += std::llround(f.def.magnitude * static_cast<double>(countsSince(e.right, f.last_encoders->right)));
  }
  f.last_encoders = e;
  e.left = minus(e.left, f.slip_left);
  e.right = minus(e.right, f.slip_right);
}

// One active fault on one sample; false: the sample is dropped.
bool apply(ActiveFault& f, sensors::SensorSample& s, SimTime t) {
  const FaultDef& d = f.def;
  switch (d.mode) {
    case Mode::Dropout: return false;
    case Mode::Intermittent: return ((t - f.clock.opened()).count() / d.period.count()) % 2 == 1;  // off, on, off…
    case Mode::Rate: return f.samples++ % static_cast<std::uint64_t>(d.keep_every) == 0;
    case Mode::Stuck:
      if (f.held) {
        const sensors::SampleStamp stamp = sensors::stampOf(s);
        s = *f.held;
        stampRef(s) = stamp;
      }
      return true;
    case Mode::Noise: offset(s, 0.0, 0.0, &f.rng, d.magnitude); return true;
    case Mode::Bias: offset(s, d.magnitude, 0.0, nullptr, 0.0); return true;
    case Mode::Drift: offset(s, d.magnitude * (t - f.clock.opened()).toSeconds(), 0.0, nullptr, 0.0); return true;
    case Mode::Garbage: garbage(s, f.rng); return true;
    case Mode::Jump: offset(s, f.jump.y(), f.jump.x(), nullptr, 0.0); return true;
    case Mode::FixLoss: std::get<sensors::GnssFix>(s).quality = sensors::FixQuality::NoFix; return true;
    case Mode::Ghosts: ghosts(f, std::get<sensors::CameraFrame>(s)); return true;
    case Mode::Misses: {
      auto& det = std::get<sensors::CameraFrame>(s).detections;
      det.erase(std::remove_if(det.begin(), det.end(), [&](const sensors::CameraDetection&) { return f.rng.bernoulli(d.probability); }),
                det.end());
      return true;
    }
    default: return true;  // Slip and Delay are handled by pass(); the rest act at other boundaries
  }
}

}  // namespace

bool SensorFaults::pass(sensors::SensorSample& s, SimTime t, SimTime& delay) {
  const Target target = targetOf(s);
  for (ActiveFault& f : schedule_.faults()) {
    if (f.def.target != target) continue;
    if (f.def.mode == Mode::Slip) {
      slip(f, std::get<sensors::EncoderSample>(s));
      continue;
    }
    if (!f.active) {
      if (f.def.mode == Mode::Stuck) f.held = s;
      continue;
    }
    if (f.def.mode == Mode::Delay) delay += f.def.delay;
    else if (!apply(f, s, t)) return false;
  }
  return true;
}

void SensorFaults::release(SimTime t, std::vector<sensors::SensorSample>& out) {
  while (!delayed_.empty()) {  // held samples in publish order (equal delays keep the order)
    auto due = std::min_element(delayed_.begin(), delayed_.end(), [](const Held& a, const Held& b) { return a.due < b.due; });
    if (due->due > t) break;
    out.push_back(std::move(due->sample));
    delayed_.erase(due);
  }
}

void SensorFaults::samples(SimTime t, std::vector<sensors::SensorSample>& samples) {
  if (schedule_.empty()) return;
  std::vector<sensors::SensorSample> out;
  out.reserve(samples.size());
  for (sensors::SensorSample& s : samples) {
    SimTime delay;
    if (!pass(s, t, delay)) continue;
    if (delay > SimTime::zero()) {
      stampRef(s).published += delay;
      delayed_.push_back({t + delay, std::move(s)});
    } else {
      out.push_back(std::move(s));
    }
  }
  release(t, out);
  samples.swap(out);
}

}  // namespace hil::faults
