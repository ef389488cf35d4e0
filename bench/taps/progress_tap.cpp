#include "bench/taps/progress_tap.hpp"

#include <cstdio>

namespace hil::bench {

using namespace std::chrono_literals;

ProgressTap::~ProgressTap() { std::fprintf(stderr, "\r\033[K"); }

void ProgressTap::observe(const Observation& o) {
  if (std::chrono::steady_clock::now() - last_ < 200ms) return;
  last_ = std::chrono::steady_clock::now();
  std::fprintf(stderr, "\r%s: %6.1f / %.0f s sim, collected %d, cleared %d   ", name_.c_str(), o.t.toSeconds(),
               duration_.toSeconds(), o.truth.captured, o.truth.cleared);
}

}  // namespace hil::bench
