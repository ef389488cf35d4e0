#include "firmware/core/planners.hpp"

#include <algorithm>
#include <memory>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

namespace fw {
namespace {

std::vector<Point> field(int n, std::uint32_t seed, float half = 5.0f) {
  Rng rng(seed);
  std::vector<Point> p;
  for (int i = 0; i < n; ++i) p.push_back({(rng.uniform() * 2 - 1) * half, (rng.uniform() * 2 - 1) * half});
  return p;
}

float bruteForceTour(const std::vector<Point>& balls) {
  std::vector<std::uint8_t> order(balls.size());
  std::iota(order.begin(), order.end(), 0);
  float best = 1e30f;
  do best = std::min(best, tripLength(balls.data(), order.data(), static_cast<int>(order.size())));
  while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(Planners, ExactOrderingIsOptimalOnSmallGroups) {
  auto scratch = std::make_unique<ExactScratch>();
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const auto balls = field(7, seed);
    std::uint8_t group[7] = {0, 1, 2, 3, 4, 5, 6}, order[7];
    const float len = orderExactly(balls.data(), group, 7, order, *scratch);
    EXPECT_NEAR(len, bruteForceTour(balls), 1e-4f);
    EXPECT_NEAR(len, tripLength(balls.data(), order, 7), 1e-4f);
  }
}

TEST(Planners, SplitFindsTheBestCutIntoTrips) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const auto balls = field(9, seed);
    std::uint8_t order[9] = {3, 1, 4, 0, 5, 8, 2, 6, 7};
    Route r;
    splitIntoTrips(balls.data(), order, 9, 3, r);
    ASSERT_TRUE(validRoute(r, 9, 3));
    // Every way to cut 9 into consecutive trips of 1..3: compositions of 9.
    float best = 1e30f;
    for (int mask = 0; mask < (1 << 8); ++mask) {  // bit i: a cut after position i
      float len = 0;
      int start = 0;
      bool ok = true;
      for (int i = 0; i < 9; ++i)
        if (i == 8 || (mask >> i & 1)) {
          ok = ok && i + 1 - start <= 3;
          len += tripLength(balls.data(), order + start, i + 1 - start);
          start = i + 1;
        }
      if (ok) best = std::min(best, len);
    }
    EXPECT_NEAR(r.length, best, 1e-4f);
    EXPECT_NEAR(r.length, routeLength(balls.data(), r), 1e-4f);
  }
}

TEST(Planners, EveryPlanVisitsEachBallOnceWithinCapacity) {
  auto exact = std::make_unique<ExactScratch>();
  auto ga = std::make_unique<GaScratch>();
  for (int n : {1, 7, 10, 30, 64}) {
    const auto balls = field(n, 3);
    Rng rng(4);
    for (const Route& r : {planGreedy(balls.data(), n, 10), planRandomGroups(balls.data(), n, 10, GroupOrder::Nearest, rng, nullptr),
                           planRandomGroups(balls.data(), n, 10, GroupOrder::Optimal, rng, exact.get()),
                           planGa(balls.data(), n, 10, GaParams{.generations = 50}, rng, *ga)}) {
      EXPECT_TRUE(validRoute(r, n, 10)) << n;
      EXPECT_NEAR(r.length, routeLength(balls.data(), r), 1e-3f);
    }
  }
}

TEST(Planners, GeneticAlgorithmBeatsGreedyOnAverage) {
  auto ga = std::make_unique<GaScratch>();
  double greedy = 0, genetic = 0;
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    const auto balls = field(30, seed);
    Rng rng(seed);
    greedy += planGreedy(balls.data(), 30, 10).length;
    genetic += planGa(balls.data(), 30, 10, GaParams{}, rng, *ga).length;
  }
  EXPECT_LT(genetic, greedy);
}

TEST(Planners, GeneticAlgorithmIsDeterministicPerSeed) {
  auto ga = std::make_unique<GaScratch>();
  const auto balls = field(30, 9);
  auto run = [&](std::uint32_t seed) {
    Rng rng(seed);
    return planGa(balls.data(), 30, 10, GaParams{.generations = 100}, rng, *ga);
  };
  const Route a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a.length, b.length);
  EXPECT_TRUE(std::equal(a.order, a.order + 30, b.order));
  EXPECT_FALSE(std::equal(a.order, a.order + 30, c.order) && a.length == c.length);
}

}  // namespace
}  // namespace fw

namespace fw {
namespace {

TEST(Planners, ResumableGeneticAlgorithmEqualsTheOneShotRun) {
  Point balls[20];
  Rng field(11);
  for (Point& p : balls) p = {field.uniform() * 10.0f - 5.0f, field.uniform() * 10.0f - 5.0f};
  auto a = std::make_unique<GaScratch>(), b = std::make_unique<GaScratch>();
  Rng r1(5), r2(5);
  const Route one = planGa(balls, 20, 8, GaParams{}, r1, *a);
  GaRun run(*b);
  run.begin(balls, 20, 8, GaParams{}, r2);
  int calls = 0;
  while (!run.advance(25)) ++calls;
  EXPECT_EQ(calls, 19);  // 500 generations, 25 at a time
  const Route two = run.best();
  EXPECT_EQ(two.length, one.length);
  EXPECT_EQ(std::vector<int>(two.order, two.order + 20), std::vector<int>(one.order, one.order + 20));
}

}  // namespace
}  // namespace fw
