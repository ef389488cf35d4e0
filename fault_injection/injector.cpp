#include "fault_injection/injector.hpp"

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

// Adds `north`/`east` metres (GNSS), or `v` in the stream's unit, to a sample.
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

}  // namespace

FaultInjector::FaultInjector(const std::vector<FaultDef>& faults, std::uint64_t seed) {
  faults_.reserve(faults.size());
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const std::string stream = "fault." + std::to_string(i);
    faults_.push_back({faults[i], WindowClock(faults[i].schedule, Rng::stream(seed, stream + ".schedule")),
                       Rng::stream(seed, stream)});
    if (faults_.back().def.name.empty())
      faults_.back().def.name = std::string(toString(faults[i].target)) + "." + std::string(toString(faults[i].mode));
  }
  window_of_.assign(faults_.size(), 0);
}

void FaultInjector::advance(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    Active& f = faults_[i];
    const bool now = f.clock.advance(t, truth, events);
    if (now && !f.was_active) {
      window_of_[i] = windows_.size();
      windows_.push_back({f.def.name, t});
      f.samples = 0;
      f.reset_sent = false;
      const double a = f.rng.uniform(0.0, 2.0 * kPi);
      f.jump = f.def.magnitude * Eigen::Vector2d{std::cos(a), std::sin(a)};
    } else if (!now && f.was_active) {
      windows_[window_of_[i]].closed = t;
    }
    f.was_active = now;
  }
}

bool FaultInjector::apply(Active& f, sensors::SensorSample& s, SimTime t) {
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
    case Mode::Ghosts: {
      auto& frame = std::get<sensors::CameraFrame>(s);
      for (int k = 0; k < static_cast<int>(std::lround(d.magnitude)); ++k) {
        sensors::CameraDetection g;
        g.u_left = f.rng.uniform(40.0, 640.0);
        g.v_left = g.v_right = f.rng.uniform(240.0, 480.0);
        g.u_right = g.u_left - f.rng.uniform(5.0, 40.0);
        g.radius_px = f.rng.uniform(2.0, 10.0);
        g.confidence = f.rng.uniform(0.3, 0.9);
        frame.detections.push_back(g);
      }
      return true;
    }
    case Mode::Misses: {
      auto& det = std::get<sensors::CameraFrame>(s).detections;
      det.erase(std::remove_if(det.begin(), det.end(), [&](const sensors::CameraDetection&) { return f.rng.bernoulli(d.probability); }),
                det.end());
      return true;
    }
    default: return true;  // Slip and Delay are handled by sensors(); the rest are not sensor faults
  }
}

void FaultInjector::sensors(std::span<const sensors::SensorSample> in, SimTime t, std::vector<sensors::SensorSample>& out) {
  if (faults_.empty()) {
    out.insert(out.end(), in.begin(), in.end());
    return;
  }
  for (const sensors::SensorSample& original : in) {
    sensors::SensorSample s = original;
    const Target target = targetOf(s);
    bool keep = true;
    SimTime delay;
    for (Active& f : faults_) {
      if (f.def.target != target || !keep) continue;
      if (f.def.mode == Mode::Slip) {  // lost counts stay lost after the window
        auto& e = std::get<sensors::EncoderSample>(s);
        if (f.last_encoders && f.was_active) {
          f.slip_left += std::llround(f.def.magnitude * static_cast<double>(static_cast<std::int32_t>(
                                                            static_cast<std::uint32_t>(e.left) - static_cast<std::uint32_t>(f.last_encoders->left))));
          f.slip_right += std::llround(f.def.magnitude * static_cast<double>(static_cast<std::int32_t>(
                                                             static_cast<std::uint32_t>(e.right) - static_cast<std::uint32_t>(f.last_encoders->right))));
        }
        f.last_encoders = e;
        e.left = static_cast<std::int32_t>(static_cast<std::uint32_t>(e.left) - static_cast<std::uint32_t>(f.slip_left));
        e.right = static_cast<std::int32_t>(static_cast<std::uint32_t>(e.right) - static_cast<std::uint32_t>(f.slip_right));
        continue;
      }
      if (!f.was_active) {
        if (f.def.mode == Mode::Stuck) f.held = s;
        continue;
      }
      if (f.def.mode == Mode::Delay) delay += f.def.delay;
      else keep = apply(f, s, t);
    }
    if (!keep) continue;
    if (delay > SimTime::zero()) {
      stampRef(s).published += delay;
      delayed_.push_back({t + delay, std::move(s)});
    } else {
      out.push_back(std::move(s));
    }
  }
  while (!delayed_.empty()) {  // held samples in publish order (equal delays keep the order)
    auto due = std::min_element(delayed_.begin(), delayed_.end(), [](const Held& a, const Held& b) { return a.due < b.due; });
    if (due->due > t) break;
    out.push_back(std::move(due->sample));
    delayed_.erase(due);
  }
}

void FaultInjector::frames(std::vector<fwif::CanFrame>& frames, Target target, SimTime t) {
  // Frames held back earlier come first: they were sent before this stop's.
  std::vector<fwif::CanFrame> released;
  for (auto it = held_frames_.begin(); it != held_frames_.end();) {
    if (it->target == target && it->due <= t) {
      released.push_back(it->frame);
      it = held_frames_.erase(it);
    } else {
      ++it;
    }
  }
  if (!released.empty()) frames.insert(frames.begin(), released.begin(), released.end());
  for (Active& f : faults_) {
    if (f.def.target != target || !f.was_active) continue;
    const auto hit = [&](const fwif::CanFrame& c) { return f.def.frame_id == kAllFrames || c.id == f.def.frame_id; };
    switch (f.def.mode) {
      case Mode::BusOff: frames.clear(); break;
      case Mode::Drop:
        frames.erase(std::remove_if(frames.begin(), frames.end(), [&](const fwif::CanFrame& c) { return hit(c) && f.rng.bernoulli(f.def.probability); }),
                     frames.end());
        break;
      case Mode::Duplicate: {
        std::vector<fwif::CanFrame> out;
        for (const fwif::CanFrame& c : frames) {
          out.push_back(c);
          if (hit(c) && f.rng.bernoulli(f.def.probability)) out.push_back(c);
        }
        frames.swap(out);
        break;
      }
      case Mode::Delay: {
        std::vector<fwif::CanFrame> now;
        for (const fwif::CanFrame& c : frames) {
          if (hit(c)) held_frames_.push_back({t + f.def.delay, target, c});
          else now.push_back(c);
        }
        frames.swap(now);
        break;
      }
      case Mode::Reorder:
        for (std::size_t i = 0; i + 1 < frames.size(); ++i)
          if (hit(frames[i]) && f.rng.bernoulli(f.def.probability)) std::swap(frames[i], frames[i + 1]), ++i;
        break;
      case Mode::Corrupt:
        for (fwif::CanFrame& c : frames)
          if (hit(c) && c.len > 0 && f.rng.bernoulli(f.def.probability)) {
            const auto bit = f.rng.below(8ULL * c.len);
            c.data[bit / 8] = static_cast<std::uint8_t>(c.data[bit / 8] ^ (1u << (bit % 8)));
          }
        break;
      default: break;
    }
  }
}

void FaultInjector::toFirmware(std::vector<fwif::CanFrame>& frames, SimTime t, const fwif::CanFrame& reset) {
  if (faults_.empty()) return;
  this->frames(frames, Target::ToFirmware, t);
  for (Active& f : faults_)
    if (f.def.mode == Mode::Reset && f.was_active && !f.reset_sent) {
      frames.push_back(reset);
      f.reset_sent = true;
    }
}

void FaultInjector::fromFirmware(std::vector<fwif::CanFrame>& frames, SimTime t) {
  if (!faults_.empty()) this->frames(frames, Target::FromFirmware, t);
}

plant::WheelCommand FaultInjector::wheels(plant::WheelCommand cmd) const {
  for (const Active& f : faults_) {
    if (!f.was_active) continue;
    double* side = f.def.target == Target::LeftWheel ? &cmd.left_rpm : (f.def.target == Target::RightWheel ? &cmd.right_rpm : nullptr);
    if (side == nullptr) continue;
    if (f.def.mode == Mode::Stall) *side = 0.0;
    if (f.def.mode == Mode::Weaken) *side *= f.def.magnitude;
  }
  return cmd;
}

plant::MechanismCommand FaultInjector::mechanisms(plant::MechanismCommand cmd) const {
  for (const Active& f : faults_) {
    if (!f.was_active || f.def.mode != Mode::Jam) continue;
    if (f.def.target == Target::Collector) cmd.brush = false;
    if (f.def.target == Target::ServeMechanism) cmd.feed = false;
  }
  return cmd;
}

}  // namespace hil::faults
