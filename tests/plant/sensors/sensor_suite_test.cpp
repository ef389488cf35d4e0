#include "plant/sensors/sensor_suite.hpp"

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/hash.hpp"
#include "plant/plant.hpp"

namespace hil::sensors {
namespace {

using namespace time_literals;

plant::PlantDef field() {
  plant::PlantDef def;
  def.scatter.count = 16;
  def.scatter.keep_out = 0.6;
  return def;
}

// Runs a plant driving an arc with the suite attached; collects everything published.
std::vector<SensorSample> run(const SensorSuiteDef& sdef, SimTime duration, std::uint64_t seed = 1) {
  plant::Plant plant(field(), seed);
  SensorSuite suite(sdef, plant.def(), seed);
  std::vector<SensorSample> out;
  for (const SensorSample& s : suite.update(plant.truth())) out.push_back(s);  // t = 0
  while (plant.now() < duration) {
    if (plant.now().count() % 5000 == 0) plant.commandWheels({80.0, 100.0}, plant.now());
    plant.step(plant.now(), plant::kDefaultStep);
    for (const SensorSample& s : suite.update(plant.truth())) {
      EXPECT_LE(stampOf(s).published, plant.now());
      EXPECT_GT(stampOf(s).published, plant.now() - plant::kDefaultStep);  // delivered at the first chance
      out.push_back(s);
    }
  }
  return out;
}

TEST(SensorSuite, RatesAndLatenciesAreExactInSimTime) {
  SensorSuiteDef def;
  def.end_laser.rate = {.rate_hz = 50.0, .latency = 30_ms, .phase = 7_ms};  // differs from the start laser
  const auto samples = run(def, 10_s + 200_ms);  // every latency has elapsed for the first 10 s
  std::map<std::string, int> in_10s;
  SimTime last_published;
  for (const SensorSample& s : samples) {
    const SampleStamp& st = stampOf(s);
    EXPECT_GE(st.published, last_published);  // publish-time order
    last_published = st.published;
    const std::string name = std::visit(
        [](const auto& x) -> std::string {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, CameraFrame>) return "camera";
          if constexpr (std::is_same_v<T, GnssFix>) return "gnss";
          if constexpr (std::is_same_v<T, EncoderSample>) return "encoders";
          if constexpr (std::is_same_v<T, ImuSample>) return "imu";
          if constexpr (std::is_same_v<T, LaserSample>) return x.which == TrackLaser::Start ? "start" : "end";
          return "?";
        },
        s);
    if (st.valid < 10_s) ++in_10s[name];
    const SimTime latency = std::visit(
        [&](const auto& x) -> SimTime {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, CameraFrame>) return def.camera.rate.latency;
          if constexpr (std::is_same_v<T, GnssFix>) return def.gnss.rate.latency;
          if constexpr (std::is_same_v<T, EncoderSample>) return def.encoders.rate.latency;
          if constexpr (std::is_same_v<T, ImuSample>) return def.imu.rate.latency;
          if constexpr (std::is_same_v<T, LaserSample>)
            return x.which == TrackLaser::Start ? def.start_laser.rate.latency : def.end_laser.rate.latency;
          return SimTime::max();
        },
        s);
    EXPECT_EQ(st.published - st.valid, latency);
  }
  EXPECT_EQ(in_10s["camera"], 300);
  EXPECT_EQ(in_10s["gnss"], 100);
  EXPECT_EQ(in_10s["encoders"], 2000);
  EXPECT_EQ(in_10s["imu"], 2000);
  EXPECT_EQ(in_10s["start"], 500);
  EXPECT_EQ(in_10s["end"], 500);
  EXPECT_EQ(in_10s.size(), 6u);
}

TEST(Schedule, KeepsItsRateOverAnHour) {
  for (double rate : {30.0, 7.0, 200.0}) {
    Schedule s(RateDef{.rate_hz = rate});
    std::int64_t taken = 0;
    for (SimTime t; t < SimTime::s(3600); t += 1_ms) taken += s.take(t);
    EXPECT_EQ(taken, static_cast<std::int64_t>(rate * 3600)) << rate << " Hz";
  }
}

TEST(SensorSuite, CameraFramesFollowTheNominalGridWithoutDrift) {
  const auto samples = run(SensorSuiteDef{}, 2_s);
  std::uint32_t k = 0;
  for (const SensorSample& s : samples)
    if (const auto* f = std::get_if<CameraFrame>(&s)) {
      EXPECT_EQ(f->stamp.seq, k);
      // Taken at the first 1 ms step at or after k/30 s (rounded to the µs).
      const SimTime grid = SimTime::us((k * 1'000'000 + 15) / 30);
      EXPECT_GE(f->stamp.valid, grid);
      EXPECT_LT(f->stamp.valid, grid + 1_ms);
      ++k;
    }
  EXPECT_GT(k, 50u);
}

std::uint64_t hashGnss(const std::vector<SensorSample>& samples) {
  Fnv1a h;
  for (const SensorSample& s : samples)
    if (const auto* g = std::get_if<GnssFix>(&s)) {
      h.f64(g->position.lat_deg);
      h.f64(g->position.lon_deg);
      h.i64(g->satellites);
    }
  return h.digest();
}

TEST(SensorSuite, AddingOrRemovingASensorNeverChangesAnothersDraws) {
  SensorSuiteDef all;
  SensorSuiteDef fewer;
  fewer.enabled.camera = false;
  fewer.enabled.imu = false;
  fewer.enabled.start_laser = false;
  EXPECT_EQ(hashGnss(run(all, 3_s)), hashGnss(run(fewer, 3_s)));
}

std::uint64_t hashAll(const std::vector<SensorSample>& samples) {
  Fnv1a h;
  for (const SensorSample& s : samples) {
    h.u64(s.index());
    h.i64(stampOf(s).valid.count());
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, CameraFrame>) {
            for (const auto& d : x.detections) h.f64(d.u_left), h.f64(d.v_right), h.u64(d.truth_id);
          } else if constexpr (std::is_same_v<T, GnssFix>) {
            h.f64(x.position.lat_deg), h.f64(x.position.lon_deg);
          } else if constexpr (std::is_same_v<T, EncoderSample>) {
            h.i64(x.left), h.i64(x.right);
          } else if constexpr (std::is_same_v<T, ImuSample>) {
            h.f64(x.accel.x()), h.f64(x.gyro.z()), h.f64(x.heading);
          } else {
            h.f64(x.range);
          }
        },
        s);
  }
  return h.digest();
}

TEST(SensorSuite, IsDeterministicForAFixedSeed) {
  EXPECT_EQ(hashAll(run(SensorSuiteDef{}, 3_s, 7)), hashAll(run(SensorSuiteDef{}, 3_s, 7)));
  EXPECT_NE(hashAll(run(SensorSuiteDef{}, 3_s, 7)), hashAll(run(SensorSuiteDef{}, 3_s, 8)));
}

TEST(SensorSuite, NextDueIsTheEarliestSampleOrPublication) {
  plant::Plant plant(field(), 1);
  SensorSuite suite(SensorSuiteDef{}, plant.def(), 1);
  EXPECT_EQ(suite.nextDue(), SimTime::zero());
  suite.update(plant.truth());  // t = 0: everything sampled; encoders published at once
  EXPECT_EQ(suite.nextDue(), 2_ms);  // the IMU sample taken at 0 publishes after its 2 ms latency
}

TEST(SensorSuite, RejectsABadDefinitionWithItsKey) {
  SensorSuiteDef def;
  def.gnss.rate.rate_hz = 0.0;
  try {
    SensorSuite suite(def, plant::PlantDef{}, 1);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "sensors.gnss.rate.rate_hz");
  }
}

}  // namespace
}  // namespace hil::sensors
