// train_pid: the paper's genetic-algorithm training of the nonlinear PID's network (Table 1:
// 200 individuals, 100 generations, tournament of 3, simulated binary crossover, Gaussian
// mutation; fitness eq. 9) on the bearing kinematics of eq. 5 with the angular velocity and
// acceleration limits, then the paper's test: 100 random targets, each run stopping once the
// robot is within 0.5 cm; mean and worst-ten final errors (Table 2). --write stores the weights
// in firmware/core/nn_pid_weights.inc, which the firmware compiles in.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/random.hpp"
#include "firmware/core/nn_pid.hpp"

namespace {

struct Target {
  double distance;  // m, S
  double bearing;   // rad, θ0
};

struct Episode {
  bool success = false;
  double time = 0.0;       // s
  double final_distance;   // m, L at the end
};

constexpr double kV0 = 0.5;      // m/s, the paper's base speed
constexpr double kSFlag = 0.005; // m, "within 0.5 cm"

// Eq. 5 in discrete time: dθ/dt = v sinθ / L − ω, dL/dt = −v cosθ.
Episode simulate(const fw::NnPidWeights& w, const Target& target) {
  fw::NnPid pid(fw::NnPidDef{}, w);
  const double dt = 0.005, limit = 4.0 * target.distance / kV0 + 2.0;
  double theta = target.bearing, L = target.distance, t = 0.0;
  while (t < limit) {
    const double omega = pid.update(static_cast<float>(theta));
    theta += (kV0 * std::sin(theta) / L - omega) * dt;
    theta = std::remainder(theta, 2.0 * M_PI);
    L -= kV0 * std::cos(theta) * dt;
    t += dt;
    if (L < kSFlag) return {true, t, std::max(L, 0.0)};
    if (L > 3.0 * target.distance) break;
  }
  return {false, t, L};
}

// Eq. 9: S / (v0 t) on success, S_flag / L − 1 otherwise.
double fitness(const fw::NnPidWeights& w, const std::vector<Target>& set) {
  double f = 0.0;
  for (const Target& tg : set) {
    const Episode e = simulate(w, tg);
    f += e.success ? tg.distance / (kV0 * e.time) : kSFlag / e.final_distance - 1.0;
  }
  return f / static_cast<double>(set.size());
}

using Genome = std::array<float, fw::kNnPidParameters>;

fw::NnPidWeights toWeights(const Genome& g) {
  fw::NnPidWeights w;
  std::copy(g.begin(), g.end(), reinterpret_cast<float*>(&w));
  return w;
}

std::vector<Target> targets(int n, std::uint64_t seed) {
  hil::Rng rng(seed);
  std::vector<Target> t;
  for (int i = 0; i < n; ++i) t.push_back({rng.uniform(1.0, 5.0), rng.uniform(-1.0, 1.0)});
  return t;
}

void evaluate(const std::vector<Genome>& pop, const std::vector<Target>& set, std::vector<double>& fit) {
  auto part = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) fit[i] = fitness(toWeights(pop[i]), set);
  };
  std::thread other(part, pop.size() / 2, pop.size());
  part(0, pop.size() / 2);
  other.join();
}

// Simulated binary crossover (Deb & Agrawal), distribution index eta, per gene.
void sbx(const Genome& a, const Genome& b, Genome& c1, Genome& c2, double eta, hil::Rng& rng) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double u = rng.uniform();
    const double beta = u <= 0.5 ? std::pow(2.0 * u, 1.0 / (eta + 1.0)) : std::pow(1.0 / (2.0 * (1.0 - u)), 1.0 / (eta + 1.0));
    c1[i] = static_cast<float>(0.5 * ((1 + beta) * a[i] + (1 - beta) * b[i]));
    c2[i] = static_cast<float>(0.5 * ((1 - beta) * a[i] + (1 + beta) * b[i]));
  }
}

void writeWeights(const std::string& path, const Genome& g, std::uint64_t seed, double best) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(path + ": cannot write");
  std::fprintf(f, "// Trained by tools/train_pid --seed %llu: best fitness (eq. 9) %.4f. Do not edit.\n",
               static_cast<unsigned long long>(seed), best);
  for (std::size_t i = 0; i < g.size(); ++i) std::fprintf(f, "%.9ef%s\n", static_cast<double>(g[i]), i + 1 < g.size() ? "," : "");
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  int population = 200, generations = 100, train_targets = 24;
  std::string write;
  CLI::App app{"train_pid: GA training of the nonlinear PID's network, and the paper's accuracy test"};
  app.add_option("--seed", seed, "seed of the GA and the training targets")->capture_default_str();
  app.add_option("--population", population)->check(CLI::Range(4, 10000))->capture_default_str();
  app.add_option("--generations", generations)->check(CLI::Range(0, 100000))->capture_default_str();
  app.add_option("--targets", train_targets, "training targets per fitness")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--write", write, "store the best weights here (firmware/core/nn_pid_weights.inc)");
  CLI11_PARSE(app, argc, argv);

  hil::Rng rng(seed);
  const std::vector<Target> train = targets(train_targets, seed ^ 0x5eed);
  std::vector<Genome> pop(static_cast<std::size_t>(population)), next(pop.size());
  for (Genome& g : pop)
    for (float& x : g) x = static_cast<float>(rng.uniform(-2.0, 2.0));
  std::vector<double> fit(pop.size());
  evaluate(pop, train, fit);
  auto best_of = [&] { return static_cast<std::size_t>(std::max_element(fit.begin(), fit.end()) - fit.begin()); };
  auto pick = [&] {  // tournament of 3
    std::size_t b = rng.below(pop.size());
    for (int k = 0; k < 2; ++k) {
      const std::size_t c = rng.below(pop.size());
      if (fit[c] > fit[b]) b = c;
    }
    return b;
  };
  for (int gen = 0; gen < generations; ++gen) {
    next[0] = pop[best_of()];  // elitism: the best survives
    for (std::size_t k = 1; k < pop.size(); k += 2) {
      Genome c1, c2;
      const Genome &a = pop[pick()], &b = pop[pick()];
      if (rng.uniform() < 0.9) sbx(a, b, c1, c2, 15.0, rng);
      else c1 = a, c2 = b;
      for (Genome* c : {&c1, &c2})
        for (float& x : *c)
          if (rng.uniform() < 1.0 / fw::kNnPidParameters) x += static_cast<float>(rng.normal(0.0, 0.3));
      next[k] = c1;
      if (k + 1 < pop.size()) next[k + 1] = c2;
    }
    pop.swap(next);
    evaluate(pop, train, fit);
    if (gen % 10 == 9) std::printf("generation %3d: best fitness %.4f\n", gen + 1, fit[best_of()]);
  }
  const Genome& best = pop[best_of()];
  const fw::NnPidWeights w = toWeights(best);
  std::printf("best fitness %.4f (paper: 0.9904)\n", fit[best_of()]);

  // The paper's test: 100 random targets, each stopping within 0.5 cm.
  std::vector<double> errors;
  int failed = 0;
  for (const Target& t : targets(100, seed ^ 0x7e57)) {
    const Episode e = simulate(w, t);
    if (e.success) errors.push_back(e.final_distance);
    else ++failed;
  }
  std::sort(errors.begin(), errors.end());
  double mean = 0.0;
  for (double e : errors) mean += e / static_cast<double>(errors.size());
  std::printf("100 random targets: %d reached, %d not; mean final error %.3e m (paper 4.31e-3 m)\nworst ten:",
              static_cast<int>(errors.size()), failed, mean);
  for (std::size_t i = errors.size() >= 10 ? errors.size() - 10 : 0; i < errors.size(); ++i) std::printf(" %.3e", errors[i]);
  std::printf("\n(paper: 4.987e-3 … 4.999e-3 m)\n");
  if (!write.empty()) writeWeights(write, best, seed, fit[best_of()]);
  return 0;
}
