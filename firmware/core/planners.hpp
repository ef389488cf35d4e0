#pragma once
// Route planners, the paper's and its baselines (Tables 4–6): nearest-ball greedy, exact
// per-group ordering (Held–Karp dynamic programming) for given groups, and the genetic
// algorithm that optimises grouping and order together. Seeded, deterministic, heap-free: the
// caller provides the working memory.

#include <cstdint>

#include "firmware/core/geometry.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/route.hpp"

namespace fw {

// Nearest-ball greedy: each trip takes the nearest remaining ball from where the robot is,
// until the storage is full; then it returns to the origin.
Route planGreedy(const Point* balls, int n, int capacity);

// Orders each group of `groups` (consecutive blocks of `order`, cut at `trip_start`) as given.
// Kinds of ordering for the paper's random-group baselines.
enum class GroupOrder : std::uint8_t { Nearest, Optimal };

inline constexpr int kMaxExactGroup = 12;  // Held–Karp: 2^12 · 12 floats = 196 KB of scratch
struct ExactScratch {
  float cost[1 << kMaxExactGroup][kMaxExactGroup];
  std::uint8_t parent[1 << kMaxExactGroup][kMaxExactGroup];
};

// Splits the balls at random into trips of `capacity` (the last may be short) and orders each
// trip by `how` (Optimal needs `scratch` and capacity <= kMaxExactGroup).
Route planRandomGroups(const Point* balls, int n, int capacity, GroupOrder how, Rng& rng, ExactScratch* scratch);

// The shortest closed tour from the origin through balls[group[0..n)] (Held–Karp); writes the
// visiting order to `order` and returns its length.
float orderExactly(const Point* balls, const std::uint8_t* group, int n, std::uint8_t* order, ExactScratch& scratch);

// The paper's genetic algorithm (Table 5): a chromosome is a visiting order of all balls; it is
// cut into trips of at most `capacity` by the optimal split of that order (so the GA chooses the
// grouping too); partially-mapped crossover, inversion mutation, tournament selection, elitism.
struct GaParams {
  int population = 43;
  int generations = 500;
  float crossover_rate = 0.75f;
  float mutation_rate = 0.25f;
  int elitism = 1;
  int tournament = 4;
};
inline constexpr int kMaxPopulation = 64;  // the paper uses 43
struct GaScratch {
  Point balls[kMaxBalls];                            // the field being planned (a copy)
  std::uint8_t genes[2][kMaxPopulation][kMaxBalls];  // current and next generation
  float fitness[kMaxPopulation];
  float between[kMaxBalls][kMaxBalls];               // m, distance(balls[a], balls[b])
  float home[kMaxBalls];                             // m, distance(origin, balls[a])
};
Route planGa(const Point* balls, int n, int capacity, const GaParams& params, Rng& rng, GaScratch& scratch);

// The same GA, resumable: a firmware runs a few generations per control cycle instead of
// stalling its loop. begin() copies the field; `rng` must outlive the run.
class GaRun {
 public:
  explicit GaRun(GaScratch& scratch) : s_(scratch) {}
  void begin(const Point* balls, int n, int capacity, const GaParams& params, Rng& rng);
  // Runs up to `generations` more generations; true once all are done.
  bool advance(int generations);
  bool done() const { return gen_ >= params_.generations; }
  Route best() const;  // the best route of the current generation

 private:
  void generation();

  GaScratch& s_;
  GaParams params_;
  Rng* rng_ = nullptr;
  int n_ = 0, capacity_ = 1, pop_ = 0, gen_ = 0, cur_ = 0;
};

// The optimal cut of `order` into trips of at most `capacity` (dynamic programming over the
// cut points); fills route with it.
void splitIntoTrips(const Point* balls, const std::uint8_t* order, int n, int capacity, Route& route);

}  // namespace fw
