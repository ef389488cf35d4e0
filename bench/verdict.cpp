#include "bench/verdict.hpp"

#include <array>

namespace hil::bench {
namespace {

constexpr std::array<std::string_view, 5> kNames = {"pass", "fail", "hang", "crash", "error"};

}  // namespace

std::string_view toString(Verdict v) { return kNames[static_cast<std::size_t>(v)]; }

std::optional<Verdict> verdictNamed(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<Verdict>(i);
  return std::nullopt;
}

int exitStatus(Verdict v) { return v == Verdict::Pass ? 0 : (v == Verdict::Error ? 3 : 1); }

}  // namespace hil::bench
