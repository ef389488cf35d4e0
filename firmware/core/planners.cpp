#include "firmware/core/planners.hpp"

#include <cstring>
#include <utility>

namespace fw {

namespace {

constexpr float kInf = 1e30f;

void shuffle(std::uint8_t* a, int n, Rng& rng) {
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>(rng.below(static_cast<std::uint32_t>(i + 1)));
    const std::uint8_t t = a[i];
    a[i] = a[j];
    a[j] = t;
  }
}

// Nearest-neighbour order of group[0..n) starting from `from`, written to order.
void orderNearest(const Point* balls, const std::uint8_t* group, int n, Point from, std::uint8_t* order) {
  bool used[kMaxBalls] = {};
  for (int k = 0; k < n; ++k) {
    int best = -1;
    float best_d = kInf;
    for (int i = 0; i < n; ++i)
      if (!used[i] && distance(from, balls[group[i]]) < best_d) best = i, best_d = distance(from, balls[group[i]]);
    used[best] = true;
    order[k] = group[best];
    from = balls[group[best]];
  }
}

}  // namespace

Route planGreedy(const Point* balls, int n, int capacity) {
  Route r;
  r.balls = n;
  bool taken[kMaxBalls] = {};
  int done = 0;
  while (done < n) {
    r.trip_start[r.trips++] = static_cast<std::uint8_t>(done);
    Point at{};
    for (int load = 0; load < capacity && done < n; ++load) {
      int best = -1;
      float best_d = kInf;
      for (int i = 0; i < n; ++i)
        if (!taken[i] && distance(at, balls[i]) < best_d) best = i, best_d = distance(at, balls[i]);
      taken[best] = true;
      r.order[done++] = static_cast<std::uint8_t>(best);
      at = balls[best];
    }
  }
  r.trip_start[r.trips] = static_cast<std::uint8_t>(n);
  r.length = routeLength(balls, r);
  return r;
}

float orderExactly(const Point* balls, const std::uint8_t* group, int n, std::uint8_t* order, ExactScratch& s) {
  if (n == 0) return 0.0f;
  const Point origin{};
  const int full = (1 << n) - 1;
  // cost[mask][j]: shortest path from the origin through the set `mask`, ending at j (in mask).
  for (int mask = 1; mask <= full; ++mask)
    for (int j = 0; j < n; ++j) s.cost[mask][j] = kInf;
  for (int j = 0; j < n; ++j) s.cost[1 << j][j] = distance(origin, balls[group[j]]);
  for (int mask = 1; mask <= full; ++mask)
    for (int j = 0; j < n; ++j) {
      if (!(mask & (1 << j)) || s.cost[mask][j] >= kInf) continue;
      for (int k = 0; k < n; ++k) {
        if (mask & (1 << k)) continue;
        const int next = mask | (1 << k);
        const float c = s.cost[mask][j] + distance(balls[group[j]], balls[group[k]]);
        if (c < s.cost[next][k]) s.cost[next][k] = c, s.parent[next][k] = static_cast<std::uint8_t>(j);
      }
    }
  int last = 0;
  float best = kInf;
  for (int j = 0; j < n; ++j)
    if (s.cost[full][j] + distance(balls[group[j]], origin) < best)
      best = s.cost[full][j] + distance(balls[group[j]], origin), last = j;
  for (int mask = full, k = n - 1; k >= 0; --k) {
    order[k] = group[last];
    const int prev = s.parent[mask][last];
    mask &= ~(1 << last);
    last = prev;
  }
  return best;
}

Route planRandomGroups(const Point* balls, int n, int capacity, GroupOrder how, Rng& rng, ExactScratch* scratch) {
  Route r;
  r.balls = n;
  std::uint8_t shuffled[kMaxBalls];
  for (int i = 0; i < n; ++i) shuffled[i] = static_cast<std::uint8_t>(i);
  shuffle(shuffled, n, rng);
  for (int start = 0; start < n; start += capacity) {
    const int size = n - start < capacity ? n - start : capacity;
    r.trip_start[r.trips++] = static_cast<std::uint8_t>(start);
    if (how == GroupOrder::Optimal && scratch != nullptr && size <= kMaxExactGroup)
      orderExactly(balls, shuffled + start, size, r.order + start, *scratch);
    else
      orderNearest(balls, shuffled + start, size, Point{}, r.order + start);
  }
  r.trip_start[r.trips] = static_cast<std::uint8_t>(n);
  r.length = routeLength(balls, r);
  return r;
}

namespace {

// The optimal split's dynamic programme over any distance source: between(a, b) for balls a, b,
// home(a) from ball a to the origin. best[i]: the shortest way to serve order[0..i) in whole
// trips; cut[i]: where its last trip starts (not kept when cut is null). Returns best[n]. With P[j] the length of the legs
// up to order[j], a trip over order[i..j] costs back[i] + P[j] − P[i] + back[j], so each
// candidate is one sum of a term of its start and a term of its end: on the Cortex-M4F a
// generation of the GA spends most of its time here.
template <typename Between, typename Home>
float splitCost(const std::uint8_t* order, int n, int capacity, std::uint8_t* cut, Between between, Home home) {
  float start[kMaxBalls], end[kMaxBalls], best[kMaxBalls + 1];  // m
  float legs = 0.0f;  // P[j]
  for (int j = 0; j < n; ++j) {
    if (j > 0) legs += between(order[j - 1], order[j]);
    const float back = home(order[j]);
    start[j] = back - legs;  // best[j] is added once it is known
    end[j] = legs + back;
  }
  best[0] = 0.0f;
  for (int i = 1; i <= n; ++i) best[i] = kInf;
  for (int i = 0; i < n; ++i) {
    const float from = best[i] + start[i];
    const int last = i + capacity < n ? i + capacity : n;
    for (int j = i; j < last; ++j) {
      const float total = from + end[j];
      if (total < best[j + 1]) {
        best[j + 1] = total;
        if (cut != nullptr) cut[j + 1] = static_cast<std::uint8_t>(i);
      }
    }
  }
  return best[n];
}

}  // namespace

void splitIntoTrips(const Point* balls, const std::uint8_t* order, int n, int capacity, Route& r) {
  std::uint8_t cut[kMaxBalls + 1] = {};
  const Point origin{};
  r.length = splitCost(
      order, n, capacity, cut, [&](int a, int b) { return distance(balls[a], balls[b]); },
      [&](int a) { return distance(origin, balls[a]); });
  r.balls = n;
  std::memcpy(r.order, order, static_cast<std::size_t>(n));
  int ends[kMaxBalls + 1], trips = 0;
  for (int at = n; at > 0; at = cut[at]) ends[trips++] = at;
  r.trips = trips;
  r.trip_start[0] = 0;
  for (int k = 0; k < trips; ++k) r.trip_start[k + 1] = static_cast<std::uint8_t>(ends[trips - 1 - k]);
}

namespace {

// A chromosome's route length from the distances begin() tabulated: the values distance() gives,
// so the GA chooses what it would with them computed each time, at a fraction of the cost (on the
// Cortex-M4F one hypotf is ~200 cycles, a generation for 16 balls 256 of them per individual).
float fitnessOf(const GaScratch& s, const std::uint8_t* genes, int n, int capacity) {
  return splitCost(
      genes, n, capacity, nullptr, [&](int a, int b) { return s.between[a][b]; }, [&](int a) { return s.home[a]; });
}

void tabulateDistances(GaScratch& s, int n) {
  const Point origin{};
  for (int a = 0; a < n; ++a) {
    s.home[a] = distance(origin, s.balls[a]);
    s.between[a][a] = 0.0f;
    for (int b = a + 1; b < n; ++b) s.between[a][b] = s.between[b][a] = distance(s.balls[a], s.balls[b]);
  }
}

int tournament(const GaScratch& s, int population, int size, Rng& rng) {
  int best = static_cast<int>(rng.below(static_cast<std::uint32_t>(population)));
  for (int k = 1; k < size; ++k) {
    const int c = static_cast<int>(rng.below(static_cast<std::uint32_t>(population)));
    if (s.fitness[c] < s.fitness[best]) best = c;
  }
  return best;
}

// Partially-mapped crossover: the child keeps a's segment [lo, hi] and fills the rest from b,
// following the mapping a[i] ↔ b[i] wherever b's gene already sits in the segment.
void pmx(const std::uint8_t* a, const std::uint8_t* b, int n, int lo, int hi, std::uint8_t* child) {
  int where_in_a[kMaxBalls];
  bool in_segment[kMaxBalls] = {};
  for (int i = 0; i < n; ++i) where_in_a[a[i]] = i;
  for (int i = lo; i <= hi; ++i) child[i] = a[i], in_segment[a[i]] = true;
  for (int i = 0; i < n; ++i) {
    if (i >= lo && i <= hi) continue;
    std::uint8_t g = b[i];
    while (in_segment[g]) g = b[where_in_a[g]];
    child[i] = g;
  }
}

void invert(std::uint8_t* g, int lo, int hi) {
  for (; lo < hi; ++lo, --hi) {
    const std::uint8_t t = g[lo];
    g[lo] = g[hi];
    g[hi] = t;
  }
}

}  // namespace

void GaRun::begin(const Point* balls, int n, int capacity, const GaParams& p, Rng& rng) {
  n_ = n;
  capacity_ = capacity;
  params_ = p;
  rng_ = &rng;
  pop_ = p.population < kMaxPopulation ? p.population : kMaxPopulation;
  gen_ = 0;
  cur_ = 0;
  std::memcpy(s_.balls, balls, static_cast<std::size_t>(n) * sizeof(Point));
  tabulateDistances(s_, n);
  for (int k = 0; k < pop_; ++k) {
    for (int i = 0; i < n; ++i) s_.genes[cur_][k][i] = static_cast<std::uint8_t>(i);
    shuffle(s_.genes[cur_][k], n, rng);
    s_.fitness[k] = fitnessOf(s_, s_.genes[cur_][k], n, capacity);
  }
}

void GaRun::generation() {
  const GaParams& p = params_;
  Rng& rng = *rng_;
  const int n = n_;
  // Elitism: the best `elitism` individuals go on unchanged. A child copied unchanged (an elite,
  // or neither crossed nor mutated) keeps its parent's fitness: about one in five children,
  // evaluated again only to get the same number. inherited[k] < 0: to evaluate.
  float inherited[kMaxPopulation];
  bool kept[kMaxPopulation] = {};
  int next = 0;
  for (; next < p.elitism && next < pop_; ++next) {
    int best = -1;
    for (int k = 0; k < pop_; ++k)
      if (!kept[k] && (best < 0 || s_.fitness[k] < s_.fitness[best])) best = k;
    kept[best] = true;
    inherited[next] = s_.fitness[best];
    std::memcpy(s_.genes[1 - cur_][next], s_.genes[cur_][best], static_cast<std::size_t>(n));
  }
  for (; next < pop_; ++next) {
    const int ia = tournament(s_, pop_, p.tournament, rng);
    const std::uint8_t* a = s_.genes[cur_][ia];
    const std::uint8_t* b = s_.genes[cur_][tournament(s_, pop_, p.tournament, rng)];
    std::uint8_t* child = s_.genes[1 - cur_][next];
    int lo = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
    int hi = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
    if (lo > hi) std::swap(lo, hi);
    const bool crossed = rng.uniform() < p.crossover_rate;
    if (crossed) pmx(a, b, n, lo, hi, child);
    else std::memcpy(child, a, static_cast<std::size_t>(n));
    const bool mutated = rng.uniform() < p.mutation_rate;
    if (mutated) {
      int i = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
      int j = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
      if (i > j) std::swap(i, j);
      invert(child, i, j);
    }
    inherited[next] = crossed || mutated ? -1.0f : s_.fitness[ia];
  }
  cur_ = 1 - cur_;
  for (int k = 0; k < pop_; ++k)
    s_.fitness[k] = inherited[k] >= 0.0f ? inherited[k] : fitnessOf(s_, s_.genes[cur_][k], n, capacity_);
}

bool GaRun::advance(int generations) {
  for (int k = 0; k < generations && gen_ < params_.generations; ++k, ++gen_) generation();
  return done();
}

Route GaRun::best() const {
  int best = 0;
  for (int k = 1; k < pop_; ++k)
    if (s_.fitness[k] < s_.fitness[best]) best = k;
  Route r;
  splitIntoTrips(s_.balls, s_.genes[cur_][best], n_, capacity_, r);
  return r;
}

Route planGa(const Point* balls, int n, int capacity, const GaParams& p, Rng& rng, GaScratch& s) {
  GaRun run(s);
  run.begin(balls, n, capacity, p, rng);
  run.advance(p.generations);
  return run.best();
}

}  // namespace fw
