// Route-first, cluster-second (Beasley 1983): a good tour through all balls, cut optimally into
// trips, is a good trip plan. Several starts guard against one unlucky nearest-first tour.
#include "bench/reference_route.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace hil::bench {
namespace {

constexpr int kMaxStarts = 32;  // nearest-first tours tried, each from a different first ball

// Node 0 is the clearing point, node k + 1 is ball k.
class Distances {
 public:
  Distances(std::span<const Eigen::Vector2d> balls, const Eigen::Vector2d& clearing) : n_(static_cast<int>(balls.size()) + 1) {
    std::vector<Eigen::Vector2d> p{clearing};
    p.insert(p.end(), balls.begin(), balls.end());
    d_.resize(static_cast<std::size_t>(n_ * n_));
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) d_[static_cast<std::size_t>(i * n_ + j)] = (p[i] - p[j]).norm();
  }
  double operator()(int a, int b) const { return d_[static_cast<std::size_t>(a * n_ + b)]; }
  int nodes() const { return n_; }

 private:
  int n_;
  std::vector<double> d_;
};

using Tour = std::vector<int>;  // ball nodes (1..n) in visiting order

Tour nearestFirst(const Distances& d, int first) {
  const int n = d.nodes() - 1;
  std::vector<bool> used(static_cast<std::size_t>(n + 1), false);
  Tour t{first};
  used[first] = true;
  while (static_cast<int>(t.size()) < n) {
    int best = -1;
    for (int k = 1; k <= n; ++k)
      if (!used[k] && (best < 0 || d(t.back(), k) < d(t.back(), best))) best = k;
    used[best] = true;
    t.push_back(best);
  }
  return t;
}

// 2-opt on the closed tour clearing → t → clearing, first improvement until none is left.
void twoOpt(const Distances& d, Tour& t) {
  Tour p{0};
  p.insert(p.end(), t.begin(), t.end());
  p.push_back(0);
  const int last = static_cast<int>(p.size()) - 2;
  for (bool improved = true; improved;) {
    improved = false;
    for (int i = 1; i < last; ++i)
      for (int j = i + 1; j <= last; ++j) {
        const double delta = d(p[i - 1], p[j]) + d(p[i], p[j + 1]) - d(p[i - 1], p[i]) - d(p[j], p[j + 1]);
        if (delta < -1e-12) {
          std::reverse(p.begin() + i, p.begin() + j + 1);
          improved = true;
        }
      }
  }
  t.assign(p.begin() + 1, p.end() - 1);
}

double tripLength(const Distances& d, const int* first, const int* end) {
  double len = d(0, *first);
  for (const int* k = first; k + 1 < end; ++k) len += d(k[0], k[1]);
  return len + d(end[-1], 0);
}

// The best cut of `t` into consecutive trips of at most `capacity` balls.
std::vector<Tour> split(const Distances& d, const Tour& t, int capacity) {
  const int n = static_cast<int>(t.size());
  std::vector<double> best(static_cast<std::size_t>(n + 1), std::numeric_limits<double>::infinity());
  std::vector<int> from(static_cast<std::size_t>(n + 1), 0);
  best[0] = 0.0;
  for (int j = 1; j <= n; ++j)
    for (int i = std::max(0, j - capacity); i < j; ++i) {
      const double c = best[i] + tripLength(d, t.data() + i, t.data() + j);
      if (c < best[j]) {
        best[j] = c;
        from[j] = i;
      }
    }
  std::vector<Tour> trips;
  for (int j = n; j > 0; j = from[j]) trips.emplace_back(t.begin() + from[j], t.begin() + j);
  std::reverse(trips.begin(), trips.end());
  return trips;
}

// Held–Karp: the exact shortest order of one trip (clearing → all of `trip` → clearing).
void exactOrder(const Distances& d, Tour& trip) {
  const int m = static_cast<int>(trip.size());
  if (m < 3 || m > kExactTrip) return;
  const std::size_t states = std::size_t{1} << m;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(states * static_cast<std::size_t>(m), inf);
  std::vector<int> prev(states * static_cast<std::size_t>(m), -1);
  const auto at = [m](std::size_t mask, int last) { return mask * static_cast<std::size_t>(m) + static_cast<std::size_t>(last); };
  for (int k = 0; k < m; ++k) cost[at(std::size_t{1} << k, k)] = d(0, trip[k]);
  for (std::size_t mask = 1; mask < states; ++mask)
    for (int last = 0; last < m; ++last) {
      const double c = cost[at(mask, last)];
      if (c == inf) continue;
      for (int next = 0; next < m; ++next) {
        const std::size_t bit = std::size_t{1} << next;
        if (mask & bit) continue;
        const double cn = c + d(trip[last], trip[next]);
        if (cn < cost[at(mask | bit, next)]) {
          cost[at(mask | bit, next)] = cn;
          prev[at(mask | bit, next)] = last;
        }
      }
    }
  const std::size_t full = states - 1;
  int last = 0;
  for (int k = 1; k < m; ++k)
    if (cost[at(full, k)] + d(trip[k], 0) < cost[at(full, last)] + d(trip[last], 0)) last = k;
  Tour order;
  for (std::size_t mask = full; last >= 0;) {
    order.push_back(trip[last]);
    const int p = prev[at(mask, last)];
    mask &= ~(std::size_t{1} << last);
    last = p;
  }
  std::reverse(order.begin(), order.end());
  trip = std::move(order);
}

double total(const Distances& d, const std::vector<Tour>& trips) {
  double len = 0.0;
  for (const Tour& t : trips) len += tripLength(d, t.data(), t.data() + t.size());
  return len;
}

}  // namespace

ReferenceRoute referenceRoute(std::span<const Eigen::Vector2d> balls, const Eigen::Vector2d& clearing, int capacity) {
  if (capacity < 1) throw std::invalid_argument("referenceRoute: capacity must be >= 1");
  ReferenceRoute out;
  if (balls.empty()) return out;
  const Distances d(balls, clearing);
  const int n = d.nodes() - 1;
  // Starts: the balls nearest the clearing point first (a trip usually begins near it).
  std::vector<int> starts(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) starts[k] = k + 1;
  std::stable_sort(starts.begin(), starts.end(), [&](int a, int b) { return d(0, a) < d(0, b); });
  starts.resize(static_cast<std::size_t>(std::min(n, kMaxStarts)));
  std::vector<Tour> best;
  double best_len = std::numeric_limits<double>::infinity();
  for (int first : starts) {
    Tour t = nearestFirst(d, first);
    twoOpt(d, t);
    std::vector<Tour> trips = split(d, t, capacity);
    for (Tour& trip : trips) exactOrder(d, trip);
    const double len = total(d, trips);
    if (len < best_len) {
      best_len = len;
      best = std::move(trips);
    }
  }
  out.length = best_len;
  for (const Tour& t : best) {
    std::vector<int>& trip = out.trips.emplace_back();
    for (int node : t) trip.push_back(node - 1);
  }
  return out;
}

double shortestTrip(std::span<const Eigen::Vector2d> balls, const Eigen::Vector2d& clearing) {
  if (balls.empty()) return 0.0;
  // Held–Karp is exact from any start order: the multi-start search is only needed beyond it.
  if (balls.size() > static_cast<std::size_t>(kExactTrip)) return referenceRoute(balls, clearing, static_cast<int>(balls.size())).length;
  const Distances d(balls, clearing);
  Tour trip(balls.size());
  for (std::size_t k = 0; k < trip.size(); ++k) trip[k] = static_cast<int>(k) + 1;
  exactOrder(d, trip);
  return tripLength(d, trip.data(), trip.data() + trip.size());
}

double routeLength(std::span<const Eigen::Vector2d> balls, const Eigen::Vector2d& clearing, const std::vector<std::vector<int>>& trips) {
  double len = 0.0;
  for (const std::vector<int>& trip : trips) {
    Eigen::Vector2d at = clearing;
    for (int k : trip) {
      len += (balls[static_cast<std::size_t>(k)] - at).norm();
      at = balls[static_cast<std::size_t>(k)];
    }
    len += (at - clearing).norm();
  }
  return len;
}

}  // namespace hil::bench
