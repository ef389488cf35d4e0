// Each fault mode changes exactly what it claims in the produced stream, only inside its window,
// and the window opens and closes at the scheduled simulated time.
#include "fault_injection/injector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace hil::faults {
namespace {

using sensors::SensorSample;

// A synthetic sensor stream: every 10 ms one sample of each kind, with values that depend on t.
std::vector<SensorSample> samplesAt(SimTime t) {
  std::vector<SensorSample> out;
  if (t.count() % 10000 != 0) return out;
  const double s = t.toSeconds();
  const auto seq = static_cast<std::uint32_t>(t.count() / 10000);
  sensors::GnssFix g;
  g.stamp = {t, t, seq};
  g.position = {41.9 + 1e-6 * s, 123.4, 50.0};
  g.quality = sensors::FixQuality::Dgps;
  sensors::ImuSample i;
  i.stamp = {t, t, seq};
  i.gyro = {0.0, 0.0, 0.1 * std::sin(s)};
  i.accel = {0.2, 0.0, 9.81};
  sensors::EncoderSample e;
  e.stamp = {t, t, seq};
  e.left = e.right = static_cast<std::int32_t>(100 * seq);
  sensors::LaserSample l;
  l.stamp = {t, t, seq};
  l.range = 0.33 - 0.001 * (seq % 10);
  sensors::CameraFrame c;
  c.stamp = {t, t, seq};
  c.detections.resize(3);
  out = {g, i, e, l, c};
  return out;
}

struct Output {
  SimTime t;
  SensorSample s;
};

// An injector attached to its own boundaries, as the run loop holds one.
struct Injected {
  FaultInjector inj;
  Boundaries at;
  Injected(const std::vector<FaultDef>& faults, std::uint64_t seed, const fwif::CanFrame& reset = {}) : inj(faults, seed, reset) {
    inj.attach(at);
  }
  void advance(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events) { at.afterStep(t, truth, events); }
  const std::vector<AppliedWindow>& windows() const { return inj.windows(); }
};

// Runs 0..10 s through an injector with `faults`; returns what came out.
std::vector<Output> run(const std::vector<FaultDef>& faults, std::vector<AppliedWindow>* windows = nullptr) {
  Injected inj(faults, 42);
  plant::Truth truth;
  std::vector<Output> out;
  for (SimTime t; t < SimTime::s(10); t += SimTime::ms(1)) {
    truth.time = t;
    inj.advance(t, truth, {});
    std::vector<SensorSample> buf = samplesAt(t);
    inj.at.samples(t, buf);
    for (auto& s : buf) out.push_back(Output{t, std::move(s)});
  }
  if (windows) *windows = inj.windows();
  return out;
}

FaultDef window(Target target, Mode mode, double at_s = 2.0, double for_s = 3.0) {
  FaultDef f;
  f.target = target;
  f.mode = mode;
  f.schedule.at = SimTime::seconds(at_s);
  f.schedule.duration = SimTime::seconds(for_s);
  return f;
}

bool inWindow(SimTime t) { return t >= SimTime::s(2) && t < SimTime::s(5); }

template <typename T>
std::vector<std::pair<SimTime, T>> only(const std::vector<Output>& out) {
  std::vector<std::pair<SimTime, T>> r;
  for (const Output& o : out)
    if (const T* x = std::get_if<T>(&o.s)) r.push_back({o.t, *x});
  return r;
}

// Every stream other than `T` is exactly the fault-free one.
template <typename T>
void othersUntouched(const std::vector<Output>& faulty) {
  const auto clean = run({});
  std::vector<std::string> a, b;
  const auto key = [](const Output& o) {
    return std::visit([&](const auto& x) { return std::to_string(o.t.count()) + ":" + typeid(x).name(); }, o.s);
  };
  for (const Output& o : clean)
    if (!std::holds_alternative<T>(o.s)) a.push_back(key(o));
  for (const Output& o : faulty)
    if (!std::holds_alternative<T>(o.s)) b.push_back(key(o));
  EXPECT_EQ(a, b);
}

TEST(FaultInjector, WithoutFaultsPassesEverythingThroughUnchanged) {
  FaultInjector none({}, 1, {});
  EXPECT_TRUE(none.empty());
  const auto a = run({}), b = run({});
  ASSERT_EQ(a.size(), 5000u);
  EXPECT_EQ(a.size(), b.size());
}

TEST(FaultInjector, AWindowOpensAndClosesAtItsScheduledTime) {
  std::vector<AppliedWindow> w;
  run({window(Target::Gnss, Mode::Dropout)}, &w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].opened, SimTime::s(2));
  EXPECT_EQ(w[0].closed, SimTime::s(5));
  FaultDef p = window(Target::Gnss, Mode::Dropout, 1.0, 0.5);
  p.schedule.kind = ScheduleDef::Kind::Periodic;
  p.schedule.period = SimTime::s(3);
  run({p}, &w);
  ASSERT_EQ(w.size(), 3u);  // 1, 4, 7 s
  EXPECT_EQ(w[2].opened, SimTime::s(7));
  EXPECT_EQ(w[2].closed, SimTime::ms(7500));
}

TEST(FaultInjector, RandomWindowsAreSeededAndEventWindowsFollowTheEvent) {
  FaultDef r = window(Target::Imu, Mode::Dropout, 0.0, 0.2);
  r.schedule.kind = ScheduleDef::Kind::Random;
  r.schedule.rate_per_s = 1.0;
  std::vector<AppliedWindow> a, b;
  run({r}, &a);
  run({r}, &b);
  ASSERT_GT(a.size(), 2u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].opened, b[i].opened);
  FaultDef e = window(Target::Gnss, Mode::Dropout, 0.5, 1.0);
  e.schedule.kind = ScheduleDef::Kind::OnEvent;
  e.schedule.event = ScheduleDef::Event::BallCaptured;
  e.schedule.nth = 2;
  Injected inj({e}, 1);
  plant::Truth truth;
  plant::PlantEvent cap;
  cap.kind = plant::EventKind::BallCaptured;
  for (SimTime t; t < SimTime::s(6); t += SimTime::ms(1)) {
    const bool now = t == SimTime::s(1) || t == SimTime::s(3);
    inj.advance(t, truth, now ? std::span<const plant::PlantEvent>(&cap, 1) : std::span<const plant::PlantEvent>());
  }
  ASSERT_EQ(inj.windows().size(), 1u);
  EXPECT_EQ(inj.windows()[0].opened, SimTime::ms(3500));
  EXPECT_EQ(inj.windows()[0].closed, SimTime::ms(4500));
}

TEST(FaultInjector, DropoutRemovesTheStreamInsideItsWindowOnly) {
  const auto out = run({window(Target::Gnss, Mode::Dropout)});
  const auto gnss = only<sensors::GnssFix>(out);
  EXPECT_EQ(gnss.size(), 1000u - 300u);
  for (const auto& [t, g] : gnss) EXPECT_FALSE(inWindow(t)) << t.str();
  othersUntouched<sensors::GnssFix>(out);
}

TEST(FaultInjector, StuckRepeatsTheLastValueBeforeTheWindowWithFreshStamps) {
  const auto out = run({window(Target::StartLaser, Mode::Stuck)});
  const auto clean = only<sensors::LaserSample>(run({}));
  const auto laser = only<sensors::LaserSample>(out);
  ASSERT_EQ(laser.size(), clean.size());
  const double before = clean[199].second.range;  // t = 1.99 s
  for (std::size_t i = 0; i < laser.size(); ++i) {
    EXPECT_EQ(laser[i].second.stamp.valid, clean[i].second.stamp.valid);
    EXPECT_EQ(laser[i].second.range, inWindow(laser[i].first) ? before : clean[i].second.range);
  }
  othersUntouched<sensors::LaserSample>(out);
}

TEST(FaultInjector, NoiseBiasAndDriftChangeOnlyTheirStreamsValueInTheWindow) {
  FaultDef noise = window(Target::Imu, Mode::Noise);
  noise.magnitude = 0.05;
  const auto imu = only<sensors::ImuSample>(run({noise}));
  const auto clean = only<sensors::ImuSample>(run({}));
  double sq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < imu.size(); ++i) {
    const double d = imu[i].second.gyro.z() - clean[i].second.gyro.z();
    EXPECT_EQ(imu[i].second.accel, clean[i].second.accel);
    if (!inWindow(imu[i].first)) EXPECT_EQ(d, 0.0);
    else sq += d * d, ++n;
  }
  EXPECT_NEAR(std::sqrt(sq / n), 0.05, 0.006);
  FaultDef bias = window(Target::EndLaser, Mode::Bias);
  bias.magnitude = 0.1;
  FaultDef drift = window(Target::Encoders, Mode::Drift);
  drift.magnitude = 50.0;  // counts per second
  const auto out = run({bias, drift});
  const auto cl = only<sensors::LaserSample>(run({})), fl = only<sensors::LaserSample>(out);
  for (std::size_t i = 0; i < fl.size(); ++i) {
    const bool end = fl[i].second.which == sensors::TrackLaser::End;
    EXPECT_NEAR(fl[i].second.range - cl[i].second.range, end && inWindow(fl[i].first) ? 0.1 : 0.0, 1e-12);
  }
  const auto ce = only<sensors::EncoderSample>(run({})), fe = only<sensors::EncoderSample>(out);
  for (std::size_t i = 0; i < fe.size(); ++i) {
    const double expected = inWindow(fe[i].first) ? std::round(50.0 * (fe[i].first - SimTime::s(2)).toSeconds()) : 0.0;
    EXPECT_EQ(fe[i].second.left - ce[i].second.left, expected) << fe[i].first.str();
  }
}

TEST(FaultInjector, DelayHoldsSamplesBackWithoutLosingAny) {
  FaultDef d = window(Target::Gnss, Mode::Delay);
  d.delay = SimTime::ms(250);
  const auto gnss = only<sensors::GnssFix>(run({d}));
  ASSERT_EQ(gnss.size(), 1000u);  // the window closes at 5 s: everything held comes out by 5.25 s
  for (const auto& [t, g] : gnss) {
    const bool delayed = inWindow(g.stamp.valid);
    EXPECT_EQ(t, g.stamp.valid + (delayed ? SimTime::ms(250) : SimTime::zero()));
    EXPECT_EQ(g.stamp.published, t);
  }
}

TEST(FaultInjector, RateAndIntermittentThinTheStreamAsScheduled) {
  FaultDef rate = window(Target::Encoders, Mode::Rate);
  rate.keep_every = 3;
  EXPECT_EQ(only<sensors::EncoderSample>(run({rate})).size(), 1000u - 300u + 100u);
  FaultDef in = window(Target::Imu, Mode::Intermittent);
  in.period = SimTime::ms(500);
  const auto imu = only<sensors::ImuSample>(run({in}));
  for (const auto& [t, s] : imu) {
    if (!inWindow(t)) continue;
    EXPECT_EQ(((t - SimTime::s(2)).count() / 500000) % 2, 1) << "a sample in an off half-period at " << t.str();
  }
  EXPECT_EQ(imu.size(), 1000u - 150u);
}

TEST(FaultInjector, GarbageReplacesValuesAndCameraGhostsAndMissesChangeDetections) {
  const auto clean = only<sensors::ImuSample>(run({}));
  const auto junk = only<sensors::ImuSample>(run({window(Target::Imu, Mode::Garbage)}));
  int changed = 0;
  for (std::size_t i = 0; i < junk.size(); ++i) {
    if (!inWindow(junk[i].first)) EXPECT_EQ(junk[i].second.gyro, clean[i].second.gyro);
    else changed += junk[i].second.gyro.z() != clean[i].second.gyro.z();
  }
  EXPECT_EQ(changed, 300);
  FaultDef ghosts = window(Target::Camera, Mode::Ghosts);
  ghosts.magnitude = 2;
  for (const auto& [t, c] : only<sensors::CameraFrame>(run({ghosts}))) EXPECT_EQ(c.detections.size(), inWindow(t) ? 5u : 3u);
  FaultDef misses = window(Target::Camera, Mode::Misses);
  misses.probability = 1.0;
  for (const auto& [t, c] : only<sensors::CameraFrame>(run({misses}))) EXPECT_EQ(c.detections.size(), inWindow(t) ? 0u : 3u);
}

TEST(FaultInjector, GnssJumpShiftsByItsMagnitudeAndFixLossKeepsFixesWithoutQuality) {
  FaultDef jump = window(Target::Gnss, Mode::Jump);
  jump.magnitude = 5.0;
  const auto clean = only<sensors::GnssFix>(run({}));
  const auto moved = only<sensors::GnssFix>(run({jump}));
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const double dn = (moved[i].second.position.lat_deg - clean[i].second.position.lat_deg) * 111320.0;
    const double de = (moved[i].second.position.lon_deg - clean[i].second.position.lon_deg) * 111320.0 *
                      std::cos(moved[i].second.position.lat_deg * 3.14159265358979 / 180.0);
    EXPECT_NEAR(std::hypot(dn, de), inWindow(moved[i].first) ? 5.0 : 0.0, 1e-3) << moved[i].first.str();
  }
  for (const auto& [t, g] : only<sensors::GnssFix>(run({window(Target::Gnss, Mode::FixLoss)})))
    EXPECT_EQ(g.quality, inWindow(t) ? sensors::FixQuality::NoFix : sensors::FixQuality::Dgps);
}

TEST(FaultInjector, EncoderSlipLosesCountsInTheWindowAndTheLossStays) {
  FaultDef slip = window(Target::Encoders, Mode::Slip);
  slip.magnitude = 0.5;
  const auto clean = only<sensors::EncoderSample>(run({}));
  const auto slipped = only<sensors::EncoderSample>(run({slip}));
  for (std::size_t i = 1; i < slipped.size(); ++i) {
    const int d = slipped[i].second.left - slipped[i - 1].second.left, c = clean[i].second.left - clean[i - 1].second.left;
    const bool slipping = inWindow(slipped[i].first);  // samples taken in the window count short
    EXPECT_EQ(d, slipping ? c / 2 : c) << slipped[i].first.str();
  }
  EXPECT_EQ(clean.back().second.left - slipped.back().second.left, 300 * 50);  // lost for good
}

TEST(FaultInjector, FrameFaultsHitTheirIdentifierOrEverythingAndOnlyInTheWindow) {
  const auto frames = [] {
    std::vector<fwif::CanFrame> f(3);
    f[0].id = 0x100, f[1].id = 0x110, f[2].id = 0x100;
    for (auto& x : f) x.len = 8;
    return f;
  };
  FaultDef drop = window(Target::ToFirmware, Mode::Drop);
  drop.frame_id = 0x100;
  FaultDef dup = window(Target::FromFirmware, Mode::Duplicate);
  Injected inj({drop, dup}, 3);
  plant::Truth truth;
  inj.advance(SimTime::s(1), truth, {});
  auto a = frames(), b = frames();
  inj.at.toFirmware(SimTime::s(1), a);
  inj.at.fromFirmware(SimTime::s(1), b);
  EXPECT_EQ(a.size(), 3u);
  EXPECT_EQ(b.size(), 3u);
  inj.advance(SimTime::s(3), truth, {});
  a = frames(), b = frames();
  inj.at.toFirmware(SimTime::s(3), a);
  inj.at.fromFirmware(SimTime::s(3), b);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].id, 0x110u);
  EXPECT_EQ(b.size(), 6u);
  Injected corrupt({window(Target::ToFirmware, Mode::Corrupt)}, 3);
  corrupt.advance(SimTime::s(3), truth, {});
  auto c = frames();
  corrupt.at.toFirmware(SimTime::s(3), c);
  for (const auto& x : c) {
    int bits = 0;
    for (int i = 0; i < 8; ++i) bits += __builtin_popcount(x.data[static_cast<std::size_t>(i)]);
    EXPECT_EQ(bits, 1);  // exactly one bit flipped in an all-zero payload
  }
  Injected off({window(Target::ToFirmware, Mode::BusOff)}, 3);
  off.advance(SimTime::s(3), truth, {});
  auto d = frames();
  off.at.toFirmware(SimTime::s(3), d);
  EXPECT_TRUE(d.empty());
}

TEST(FaultInjector, FrameDelayAndReorderKeepEveryFrameButChangeWhenAndInWhichOrder) {
  FaultDef delay = window(Target::ToFirmware, Mode::Delay);
  delay.delay = SimTime::ms(20);
  delay.frame_id = 0x100;
  Injected inj({delay}, 3);
  plant::Truth truth;
  std::vector<std::pair<SimTime, std::uint32_t>> seen;
  for (SimTime t = SimTime::ms(4990); t <= SimTime::ms(5040); t += SimTime::ms(5)) {
    inj.advance(t, truth, {});
    std::vector<fwif::CanFrame> f(2);
    f[0].id = 0x100, f[1].id = 0x110;
    f[0].data[0] = static_cast<std::uint8_t>(t.count() / 5000);
    inj.at.toFirmware(t, f);
    for (const auto& x : f) seen.push_back({t, x.id == 0x100 ? 0x100u + x.data[0] : x.id});
  }
  // 0x100 sent at 4.990 and 4.995 s (window open until 5 s) arrives 20 ms late; after 5 s on time.
  int on_time_110 = 0;
  for (const auto& [t, id] : seen) on_time_110 += id == 0x110;
  EXPECT_EQ(on_time_110, 11);
  EXPECT_EQ(std::count(seen.begin(), seen.end(), std::pair{SimTime::ms(5010), 0x100u + 998u % 256u}), 1);
  EXPECT_EQ(std::count(seen.begin(), seen.end(), std::pair{SimTime::ms(5015), 0x100u + 999u % 256u}), 1);
  EXPECT_EQ(std::count(seen.begin(), seen.end(), std::pair{SimTime::ms(5000), 0x100u + 1000u % 256u}), 1);
  FaultDef reorder = window(Target::FromFirmware, Mode::Reorder);
  reorder.probability = 1.0;
  Injected r({reorder}, 3);
  r.advance(SimTime::s(3), truth, {});
  std::vector<fwif::CanFrame> f(4);
  for (std::size_t i = 0; i < 4; ++i) f[i].id = static_cast<std::uint32_t>(0x200 + i);
  r.at.fromFirmware(SimTime::s(3), f);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].id, 0x201u);
  EXPECT_EQ(f[1].id, 0x200u);
  EXPECT_EQ(f[2].id, 0x203u);
  EXPECT_EQ(f[3].id, 0x202u);
}

TEST(FaultInjector, ActuatorFaultsChangeTheCommandsAsObeyedAndResetIsSentOncePerWindow) {
  FaultDef stall = window(Target::LeftWheel, Mode::Stall);
  FaultDef weak = window(Target::RightWheel, Mode::Weaken);
  weak.magnitude = 0.5;
  FaultDef jam = window(Target::ServeMechanism, Mode::Jam);
  FaultDef reset = window(Target::Firmware, Mode::Reset);
  fwif::CanFrame r;
  r.id = 0x011;
  Injected inj({stall, weak, jam, reset}, 1, r);
  plant::Truth truth;
  inj.advance(SimTime::s(1), truth, {});
  EXPECT_EQ(inj.at.wheels({100, 100}).left_rpm, 100);
  EXPECT_TRUE(inj.at.mechanisms({true, true, true, true}).feed);
  inj.advance(SimTime::s(2), truth, {});
  const plant::WheelCommand w = inj.at.wheels({100, 100});
  EXPECT_EQ(w.left_rpm, 0.0);
  EXPECT_EQ(w.right_rpm, 50.0);
  const plant::MechanismCommand m = inj.at.mechanisms({true, true, true, true});
  EXPECT_FALSE(m.feed);
  EXPECT_TRUE(m.brush && m.turntable && m.serve_wheel);
  std::vector<fwif::CanFrame> f;
  inj.at.toFirmware(SimTime::s(2), f);
  inj.at.toFirmware(SimTime::s(2), f);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].id, 0x011u);
}

// "$…*hh\r\n" with the XOR of the body as hh.
bool validNmea(const std::string& line) {
  const std::size_t star = line.rfind('*');
  if (line.empty() || line[0] != '$' || star == std::string::npos || star + 5 != line.size() || line.substr(star + 3) != "\r\n")
    return false;
  unsigned x = 0;
  for (std::size_t i = 1; i < star; ++i) x ^= static_cast<unsigned char>(line[i]);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", x);
  return line.compare(star + 1, 2, hex) == 0;
}

TEST(LineFaults, EachDamageLeavesALineNoNmeaReaderAcceptsStillEndingItsLine) {
  const std::string gga = "$GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,*76\r\n";
  ASSERT_TRUE(validNmea(gga));
  Rng rng(5);
  for (const LineDamage how : {LineDamage::Checksum, LineDamage::Character, LineDamage::Cut, LineDamage::Noise})
    for (int i = 0; i < 50; ++i) {
      std::string line = gga;
      damageLine(line, how, rng);
      EXPECT_FALSE(validNmea(line)) << static_cast<int>(how) << ": " << line;
      EXPECT_EQ(line.substr(line.size() - 2), "\r\n");
      EXPECT_EQ(line.find('\n'), line.size() - 1) << "one line stays one line";
      if (how == LineDamage::Noise) {
        EXPECT_EQ(line.find('$'), std::string::npos);
      }
    }
}

TEST(LineFaults, OnlyAnOpenGnssGarbageWindowDamagesLines) {
  FaultDef garbage{.target = Target::Gnss, .mode = Mode::Garbage};
  garbage.schedule.at = SimTime::s(1);
  garbage.schedule.duration = SimTime::s(1);
  FaultDef noise{.target = Target::Gnss, .mode = Mode::Noise};  // acts on the fixes, not the lines
  noise.magnitude = 1.0;
  FaultInjector injector({garbage, noise}, 9, fwif::CanFrame{});
  Boundaries b;
  injector.attach(b);
  const std::string gga = "$GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,*76\r\n";
  for (const auto& [at, damaged] : {std::pair{SimTime::ms(500), false}, {SimTime::ms(1500), true}, {SimTime::ms(2500), false}}) {
    b.afterStep(at, plant::Truth{}, {});
    std::string line = gga;
    b.serialLine(at, line);
    EXPECT_EQ(line != gga, damaged) << at.toSeconds() << " s: " << line;
  }
}

TEST(FaultDefinition, RejectsAModeTheTargetDoesNotHaveAndImpossibleParameters) {
  FaultDef f = window(Target::Gnss, Mode::Stall);
  EXPECT_THROW(f.validate("faults[0]"), ConfigError);
  try {
    f.validate("faults[0]");
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "faults[0].mode");
  }
  FaultDef p = window(Target::Imu, Mode::Noise);
  p.magnitude = -1.0;
  EXPECT_THROW(p.validate("f"), ConfigError);
  FaultDef r = window(Target::Imu, Mode::Dropout);
  r.schedule.kind = ScheduleDef::Kind::Periodic;
  EXPECT_THROW(r.validate("f"), ConfigError);  // no period
}

}  // namespace
}  // namespace hil::faults
