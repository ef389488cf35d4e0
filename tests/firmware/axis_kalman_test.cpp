#include "firmware/core/axis_kalman.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace fw {
namespace {

// Two cycles worked by hand with the joint 2×2 update (H = I, R diagonal), in double precision.
TEST(AxisKalman, MatchesAHandComputedTwoStepExample) {
  const double dt = 0.005, q = 1e-3, rs = 3.0, rv = 1e-2;
  double s = 0, v = 0, P[2][2] = {{1e-3, 0}, {0, 1e-3}};
  auto cycle = [&](double a, double zs, double zv) {
    s += dt * v + 0.5 * dt * dt * a;
    v += dt * a;
    const double p00 = P[0][0] + dt * (P[0][1] + P[1][0]) + dt * dt * P[1][1] + q, p01 = P[0][1] + dt * P[1][1],
                 p11 = P[1][1] + q;
    // K = P (P + R)^-1 for the symmetric P.
    const double a00 = p00 + rs, a01 = p01, a11 = p11 + rv, det = a00 * a11 - a01 * a01;
    const double i00 = a11 / det, i01 = -a01 / det, i11 = a00 / det;
    const double k00 = p00 * i00 + p01 * i01, k01 = p00 * i01 + p01 * i11;
    const double k10 = p01 * i00 + p11 * i01, k11 = p01 * i01 + p11 * i11;
    const double es = zs - s, ev = zv - v;
    s += k00 * es + k01 * ev;
    v += k10 * es + k11 * ev;
    const double n00 = (1 - k00) * p00 - k01 * p01, n01 = (1 - k00) * p01 - k01 * p11;
    const double n11 = -k10 * p01 + (1 - k11) * p11;
    P[0][0] = n00;
    P[0][1] = P[1][0] = n01;
    P[1][1] = n11;
  };
  AxisKalman kf;
  cycle(0.8, 0.3, 0.1);
  kf.predict(0.8f);
  kf.updatePosition(0.3f);
  kf.updateVelocity(0.1f);
  cycle(-0.2, 0.25, 0.12);
  kf.predict(-0.2f);
  kf.updatePosition(0.25f);
  kf.updateVelocity(0.12f);
  EXPECT_NEAR(kf.position(), s, 1e-6);
  EXPECT_NEAR(kf.velocity(), v, 1e-6);
  EXPECT_NEAR(kf.p(0, 0), P[0][0], 1e-7);
  EXPECT_NEAR(kf.p(0, 1), P[0][1], 1e-7);
  EXPECT_NEAR(kf.p(1, 1), P[1][1], 1e-7);
}

// A constant-acceleration run with a noisy accelerometer, GNSS (σ 0.3 m, 10 Hz) and encoder
// speed (σ 0.05 m/s): the filter beats the raw GNSS position.
TEST(AxisKalman, TracksAConstantAccelerationRunBetterThanItsGnss) {
  std::mt19937 gen(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  AxisKalman kf;
  double s = 0, v = 0, err_kf = 0, err_gnss = 0;
  int fixes = 0;
  const double a = 0.2;
  for (int k = 1; k <= 4000; ++k) {  // 20 s
    s += 0.005 * v + 0.5 * 0.005 * 0.005 * a;
    v += 0.005 * a;
    kf.predict(static_cast<float>(a + 0.05 * n01(gen)));
    kf.updateVelocity(static_cast<float>(v + 0.05 * n01(gen)));
    if (k % 20 == 0) {
      const double z = s + 0.3 * n01(gen);
      kf.updatePosition(static_cast<float>(z));
      err_gnss += std::abs(z - s);
      err_kf += std::abs(kf.position() - s);
      ++fixes;
    }
  }
  EXPECT_LT(err_kf / fixes, 0.5 * err_gnss / fixes);
  EXPECT_NEAR(kf.velocity(), v, 0.05);
}

}  // namespace
}  // namespace fw
