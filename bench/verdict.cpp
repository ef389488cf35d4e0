#include "bench/verdict.hpp"

#include <array>

namespace hil::bench {
namespace {

constexpr std::array<std::string_view, 6> kNames = {"pass", "fail", "hang", "crash", "error", "inconclusive"};

}  // namespace

std::string_view toString(Verdict v) { return kNames[static_cast<std::size_t>(v)]; }

std::optional<Verdict> verdictNamed(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<Verdict>(i);
  return std::nullopt;
}

int exitStatus(Verdict v) {
  switch (v) {
    case Verdict::Pass: return 0;
    case Verdict::Error: return 3;
    case Verdict::Inconclusive: return 4;
    case Verdict::Fail: case Verdict::Hang: case Verdict::Crash: break;
  }
  return 1;
}

}  // namespace hil::bench
