#pragma once
// Seeded random streams. Every consumer (a sensor, the ball scatter, a fault schedule) owns one
// stream derived from the run seed and its own name, so adding or removing a consumer never
// changes another consumer's draws. The generator is xoshiro256** (Blackman & Vigna); the
// distributions are written here rather than taken from <random>, whose algorithms differ
// between standard libraries, so a seed means the same numbers everywhere.

#include <array>
#include <cstdint>
#include <string_view>

namespace hil {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  // The stream called `name` of the run seeded with `run_seed`.
  static Rng stream(std::uint64_t run_seed, std::string_view name);

  std::uint64_t next();
  // Uniform in [0, 1), 53 random bits.
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), unbiased (Lemire's multiply-and-reject); 0 when n is 0.
  std::uint64_t below(std::uint64_t n);
  // Standard normal by Box–Muller; each call consumes exactly two uniforms.
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  bool bernoulli(double p) { return uniform() < p; }
  // Exponential with the given rate (1/mean), rate > 0.
  double exponential(double rate);

 private:
  std::array<std::uint64_t, 4> s_{};
};

// SplitMix64 step: a well-mixed 64-bit function, used for seeding and seed derivation.
std::uint64_t splitmix64(std::uint64_t& state);

}  // namespace hil
