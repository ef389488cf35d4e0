#include "plant/sensors/gnss.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/units.hpp"

namespace hil::sensors {
namespace {

using namespace time_literals;

struct Errors {
  std::vector<double> east, north;
};

Errors sampleErrors(const GnssDef& def, int n, const Eigen::Vector2d& at = {1.0, -2.0}) {
  Gnss gnss(def);
  plant::Truth truth;
  truth.chassis.pose = {at, 0.3};
  Rng rng(9);
  Errors e;
  for (int i = 0; i < n; ++i) {
    const SimTime t = SimTime::ms(100) * i;
    const GnssFix fix = gnss.sample(truth, t, rng);
    const Eigen::Vector3d enu = gnss.plane().toEnu(fix.position);
    e.east.push_back(enu.x() - at.x());
    e.north.push_back(enu.y() - at.y());
  }
  return e;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

TEST(Gnss, WhiteNoiseHasItsStandardDeviation) {
  GnssDef def;
  def.bias_sigma = 0.0;
  const Errors e = sampleErrors(def, 8000);
  EXPECT_NEAR(mean(e.east), 0.0, 0.005);
  EXPECT_NEAR(mean(e.north), 0.0, 0.005);
  EXPECT_NEAR(stddev(e.east), def.noise, 0.05 * def.noise);
  EXPECT_NEAR(stddev(e.north), def.noise, 0.05 * def.noise);
}

TEST(Gnss, BiasWandersSlowly) {
  GnssDef def;
  def.noise = 0.0;
  const Errors e = sampleErrors(def, 40000);  // 4000 s of fixes, many correlation times
  EXPECT_NEAR(stddev(e.east), def.bias_sigma, 0.25 * def.bias_sigma);
  std::vector<double> steps;
  for (std::size_t i = 1; i < e.east.size(); ++i) steps.push_back(e.east[i] - e.east[i - 1]);
  // Between fixes 0.1 s apart the bias moves by sigma·sqrt(2(1 - exp(-dt/tau))).
  const double expected = def.bias_sigma * std::sqrt(2 * (1 - std::exp(-0.1 / def.bias_tau)));
  EXPECT_NEAR(stddev(steps), expected, 0.05 * expected);
}

TEST(Gnss, ReportsFixQualityAndSatellites) {
  GnssDef def;
  Gnss gnss(def);
  Rng rng(2);
  plant::Truth truth;
  for (int i = 0; i < 2000; ++i) {
    const GnssFix f = gnss.sample(truth, SimTime::ms(100) * i, rng);
    EXPECT_EQ(f.quality, def.quality);
    EXPECT_GE(f.satellites, def.satellites - 3);
    EXPECT_LE(f.satellites, def.satellites + 3);
    EXPECT_EQ(f.stamp.published - f.stamp.valid, def.rate.latency);
  }
}

TEST(Gnss, HdopGrowsAsSatellitesAreLostAndNoFixHasNone) {
  GnssDef def;
  Gnss gnss(def);
  Rng rng(2);
  plant::Truth truth;
  for (int i = 0; i < 3000; ++i) {
    const GnssFix f = gnss.sample(truth, SimTime::ms(100) * i, rng);
    EXPECT_NEAR(f.hdop, def.hdop * def.satellites / f.satellites, 1e-12);
  }
  def.quality = FixQuality::NoFix;
  Gnss lost(def);
  const GnssFix f = lost.sample(truth, SimTime::zero(), rng);
  EXPECT_EQ(f.quality, FixQuality::NoFix);
  EXPECT_EQ(f.satellites, 0);
}

TEST(Gnss, AntennaOffsetMovesWithTheHeading) {
  GnssDef def;
  def.noise = def.bias_sigma = def.vertical_noise = 0.0;
  def.antenna_offset = {-0.1, 0.0};
  Gnss gnss(def);
  plant::Truth truth;
  truth.chassis.pose = {{2.0, 1.0}, 0.5 * kPi};  // facing north: the antenna is 10 cm south
  Rng rng(1);
  const Eigen::Vector3d enu = gnss.plane().toEnu(gnss.sample(truth, SimTime::zero(), rng).position);
  EXPECT_NEAR(enu.x(), 2.0, 1e-6);
  EXPECT_NEAR(enu.y(), 0.9, 1e-6);
}

}  // namespace
}  // namespace hil::sensors
