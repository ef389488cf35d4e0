#pragma once
// The firmware's own seeded random numbers (xorshift32 after a SplitMix-style scramble of the
// seed): small, deterministic on every target, no state outside the object.

#include <cstdint>

namespace fw {

class Rng {
 public:
  explicit Rng(std::uint32_t seed) {
    std::uint32_t z = seed + 0x9E3779B9u;
    z = (z ^ (z >> 16)) * 0x85EBCA6Bu;
    z = (z ^ (z >> 13)) * 0xC2B2AE35u;
    state_ = (z ^ (z >> 16)) | 1u;  // never zero
  }
  std::uint32_t next() {
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    return state_;
  }
  // Uniform in [0, n), n > 0 (multiply-shift; the bias is below 2^-32 · n).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(next()) * n) >> 32);
  }
  float uniform() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)

 private:
  std::uint32_t state_;
};

}  // namespace fw
