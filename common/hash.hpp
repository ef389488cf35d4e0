#pragma once
// A streaming 64-bit FNV-1a hash for determinism checks: feed it the exact bytes of values and
// compare digests between runs, processes and machines.

#include <bit>
#include <cstdint>
#include <string_view>

namespace hil {

class Fnv1a {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001b3ULL;
    }
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void i64(std::int64_t v) { bytes(&v, sizeof v); }
  // Hashes the bit pattern, so -0.0 and 0.0 differ: a determinism hash must see every bit.
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void str(std::string_view s) { u64(s.size()); bytes(s.data(), s.size()); }
  std::uint64_t digest() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace hil
