#pragma once
// Simulated time: an integer count of microseconds. Used both for instants (since the start of a
// run) and for spans. Integer so that time never drifts and equal runs compare bit for bit.

#include <cassert>
#include <cmath>
#include <compare>
#include <cstdint>
#include <limits>
#include <string>

namespace hil {

class SimTime {
 public:
  constexpr SimTime() = default;

  static constexpr SimTime us(std::int64_t n) { return SimTime{n}; }
  static constexpr SimTime ms(std::int64_t n) { return SimTime{n * 1'000}; }
  static constexpr SimTime s(std::int64_t n) { return SimTime{n * 1'000'000}; }
  // Rounds to the nearest microsecond (ties away from zero).
  static SimTime seconds(double s) {
    assert(std::isfinite(s) && std::abs(s) < 9.2e12);  // within ±292 000 years
    return SimTime{static_cast<std::int64_t>(std::llround(s * 1e6))};
  }
  static constexpr SimTime zero() { return SimTime{0}; }
  static constexpr SimTime max() { return SimTime{std::numeric_limits<std::int64_t>::max()}; }
  static constexpr SimTime min() { return SimTime{std::numeric_limits<std::int64_t>::min()}; }

  constexpr std::int64_t count() const { return us_; }
  constexpr double toSeconds() const { return static_cast<double>(us_) * 1e-6; }

  constexpr auto operator<=>(const SimTime&) const = default;

  constexpr SimTime& operator+=(SimTime o) { us_ += o.us_; return *this; }
  constexpr SimTime& operator-=(SimTime o) { us_ -= o.us_; return *this; }
  friend constexpr SimTime operator+(SimTime a, SimTime b) { return SimTime{a.us_ + b.us_}; }
  friend constexpr SimTime operator-(SimTime a, SimTime b) { return SimTime{a.us_ - b.us_}; }
  friend constexpr SimTime operator-(SimTime a) { return SimTime{-a.us_}; }
  friend constexpr SimTime operator*(SimTime a, std::int64_t k) { return SimTime{a.us_ * k}; }
  friend constexpr SimTime operator*(std::int64_t k, SimTime a) { return SimTime{a.us_ * k}; }
  // Whole number of spans b (> 0) in a, truncated towards zero.
  friend constexpr std::int64_t operator/(SimTime a, SimTime b) { return assert(b.us_ != 0), a.us_ / b.us_; }
  friend constexpr SimTime operator%(SimTime a, SimTime b) { return assert(b.us_ != 0), SimTime{a.us_ % b.us_}; }

  // "12.345678s": exact, for logs and error messages.
  std::string str() const;

 private:
  constexpr explicit SimTime(std::int64_t us) : us_(us) {}
  std::int64_t us_ = 0;
};

inline std::string SimTime::str() const {
  const std::uint64_t a = us_ < 0 ? 0 - static_cast<std::uint64_t>(us_) : static_cast<std::uint64_t>(us_);
  std::string frac = std::to_string(a % 1'000'000);
  frac.insert(0, 6 - frac.size(), '0');
  return (us_ < 0 ? "-" : "") + std::to_string(a / 1'000'000) + "." + frac + "s";
}

namespace time_literals {
constexpr SimTime operator""_us(unsigned long long n) { return SimTime::us(static_cast<std::int64_t>(n)); }
constexpr SimTime operator""_ms(unsigned long long n) { return SimTime::ms(static_cast<std::int64_t>(n)); }
constexpr SimTime operator""_s(unsigned long long n) { return SimTime::s(static_cast<std::int64_t>(n)); }
}  // namespace time_literals

}  // namespace hil
