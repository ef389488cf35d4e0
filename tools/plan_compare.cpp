// plan_compare: the paper's route-planning comparison (Tables 4 and 6). Random fields of 30 balls,
// storage for 10 per trip, every trip from and back to the clearing point; each planner's mean
// route length, mean error rate r = (s - s_min) / s against the best planner of the same trial
// (eq. 19), and mean planning time. Prints a Markdown table (RESULTS.md).

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "firmware/core/planners.hpp"

namespace {

struct Method {
  const char* name;
  const char* paper;  // the paper's mean length for it, where it gives one
  double length = 0, error_rate = 0, seconds = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int trials = 80, balls = 30, capacity = 10;
  double half = 5.0;
  std::uint32_t seed = 1;
  CLI::App app{"plan_compare: greedy vs DP with random groups vs the genetic algorithm"};
  app.add_option("--trials", trials, "random fields")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--balls", balls, "balls per field")->check(CLI::Range(1, fw::kMaxBalls))->capture_default_str();
  app.add_option("--capacity", capacity, "balls per trip")->check(CLI::Range(1, fw::kMaxExactGroup))->capture_default_str();
  app.add_option("--half-size", half, "the field is [-h, h]² metres")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--seed", seed, "seed of the fields and of the planners")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::vector<Method> m = {{"random groups, nearest-ball order (Table 4 greedy)", "191.12"},
                           {"random groups, exact order by DP (Table 4 / 6 DP)", "176.21 / 177.87"},
                           {"nearest-ball greedy, trips cut when full", "—"},
                           {"genetic algorithm, grouping + order (Table 6 GA)", "122.83"}};
  auto exact = std::make_unique<fw::ExactScratch>();
  auto ga = std::make_unique<fw::GaScratch>();
  fw::Rng field_rng(seed);
  for (int t = 0; t < trials; ++t) {
    std::vector<fw::Point> p(static_cast<std::size_t>(balls));
    for (auto& b : p) {
      b.x = static_cast<float>((field_rng.uniform() * 2.0f - 1.0f) * half);
      b.y = static_cast<float>((field_rng.uniform() * 2.0f - 1.0f) * half);
    }
    fw::Rng plan_rng(seed * 7919u + static_cast<std::uint32_t>(t));
    double len[4], sec[4];
    auto timed = [&](int k, auto&& plan) {
      const auto t0 = std::chrono::steady_clock::now();
      const fw::Route r = plan();
      sec[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      len[k] = r.length;
    };
    fw::Rng groups_a = plan_rng, groups_b = plan_rng;  // both baselines get the same random groups
    timed(0, [&] { return fw::planRandomGroups(p.data(), balls, capacity, fw::GroupOrder::Nearest, groups_a, nullptr); });
    timed(1, [&] { return fw::planRandomGroups(p.data(), balls, capacity, fw::GroupOrder::Optimal, groups_b, exact.get()); });
    timed(2, [&] { return fw::planGreedy(p.data(), balls, capacity); });
    timed(3, [&] { return fw::planGa(p.data(), balls, capacity, fw::GaParams{}, plan_rng, *ga); });
    double best = len[0];
    for (double l : len) best = l < best ? l : best;
    for (int k = 0; k < 4; ++k) {
      m[static_cast<std::size_t>(k)].length += len[k] / trials;
      m[static_cast<std::size_t>(k)].error_rate += (len[k] - best) / len[k] / trials;
      m[static_cast<std::size_t>(k)].seconds += sec[k] / trials;
    }
  }
  std::printf("%d random fields of %d balls in [-%.1f, %.1f]² m, %d per trip, seed %u\n\n", trials, balls, half, half,
              capacity, seed);
  std::printf("| planner | mean length (m) | paper (m) | mean error rate | mean time (s) |\n|---|---|---|---|---|\n");
  for (const Method& x : m)
    std::printf("| %s | %.2f | %s | %.3f | %.2e |\n", x.name, x.length, x.paper, x.error_rate, x.seconds);
  std::printf("\nGA / DP with random groups: %.3f (paper: 122.83 / 177.87 = 0.691)\n", m[3].length / m[1].length);
  return 0;
}
