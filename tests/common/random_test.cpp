#include "common/random.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace hil {
namespace {

std::vector<std::uint64_t> draw(Rng rng, int n) {
  std::vector<std::uint64_t> v;
  for (int i = 0; i < n; ++i) v.push_back(rng.next());
  return v;
}

TEST(Rng, SameSeedGivesTheSameSequence) {
  EXPECT_EQ(draw(Rng(42), 100), draw(Rng(42), 100));
  EXPECT_NE(draw(Rng(42), 100), draw(Rng(43), 100));
}

TEST(Rng, SequenceIsPinnedAcrossBuilds) {
  // xoshiro256** seeded by SplitMix64(0): a changed value means every recorded seed changed meaning.
  Rng rng(0);
  EXPECT_EQ(rng.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(rng.next(), 0xbf6e1f784956452aULL);
}

TEST(Rng, NamedStreamsAreIndependentOfEachOther) {
  const auto gnss = draw(Rng::stream(7, "sensor.gnss"), 50);
  EXPECT_NE(gnss, draw(Rng::stream(7, "sensor.imu"), 50));
  EXPECT_NE(gnss, draw(Rng::stream(8, "sensor.gnss"), 50));
  // Creating and using other streams first does not disturb this one.
  Rng other = Rng::stream(7, "sensor.camera");
  for (int i = 0; i < 1000; ++i) other.next();
  EXPECT_EQ(gnss, draw(Rng::stream(7, "sensor.gnss"), 50));
}

TEST(Rng, UniformHasTheMeanAndVarianceOfU01) {
  Rng rng(1);
  const int n = 200'000;
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.003);
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
}

TEST(Rng, NormalHasTheRequestedMeanAndDeviation) {
  Rng rng(2);
  const int n = 200'000;
  double sum = 0, sum2 = 0;
  int beyond_3_sigma = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(3.0, 0.5);
    sum += x;
    sum2 += x * x;
    beyond_3_sigma += std::abs(x - 3.0) > 1.5;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 3.0, 0.005);
  EXPECT_NEAR(sd, 0.5, 0.005);
  EXPECT_NEAR(static_cast<double>(beyond_3_sigma) / n, 0.0027, 0.0008);
}

TEST(Rng, BelowIsUniformOverItsRange) {
  Rng rng(3);
  std::vector<int> hist(7, 0);
  for (int i = 0; i < 70'000; ++i) ++hist[rng.below(7)];
  for (int count : hist) EXPECT_NEAR(count, 10'000, 400);
}

TEST(Rng, ExponentialHasMeanOneOverRate) {
  Rng rng(4);
  double sum = 0;
  for (int i = 0; i < 100'000; ++i) sum += rng.exponential(4.0);
  EXPECT_NEAR(sum / 100'000, 0.25, 0.004);
}

}  // namespace
}  // namespace hil
