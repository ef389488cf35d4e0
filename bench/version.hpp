#pragma once
// hilbench's version, from CMakeLists.txt's project(VERSION) (bench/CMakeLists.txt passes it):
// in --version, report.json and the MCAP header.

#include <string_view>

namespace hil::bench {

inline constexpr std::string_view kBenchVersion = HIL_BENCH_VERSION;

}  // namespace hil::bench
