#pragma once
// Time since `since`, never wrapping: in free-running mode a cycle can run at its scheduled time
// after a frame handled "now" has stamped something later; that reads as no time elapsed.

#include <cstdint>

namespace fw {

constexpr std::uint64_t elapsedUs(std::uint64_t now_us, std::uint64_t since_us) { return now_us > since_us ? now_us - since_us : 0; }

}  // namespace fw
