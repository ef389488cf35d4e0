#pragma once
// First-order Gauss–Markov process: a slowly wandering bias with stationary standard deviation
// sigma and correlation time tau, updated exactly for any interval.

#include <cmath>

#include "common/random.hpp"

namespace hil::sensors {

class GaussMarkov {
 public:
  GaussMarkov(double sigma, double tau) : sigma_(sigma), tau_(tau) {}

  // Starts from a draw of the stationary distribution (a turn-on bias).
  void start(Rng& rng) { x_ = sigma_ * rng.normal(); }
  double step(double dt, Rng& rng) {
    if (dt != dt_) {  // sensors sample at a fixed rate: compute the coefficients once
      dt_ = dt;
      a_ = std::exp(-dt / tau_);
      drive_ = sigma_ * std::sqrt(1.0 - a_ * a_);
    }
    x_ = a_ * x_ + drive_ * rng.normal();
    return x_;
  }
  double value() const { return x_; }

 private:
  double sigma_;
  double tau_;
  double x_ = 0.0;
  double dt_ = -1.0;  // interval the coefficients below belong to
  double a_ = 0.0;
  double drive_ = 0.0;
};

}  // namespace hil::sensors
