#pragma once
// What the run tests share (tests/bench/run_test.cpp, recheck_test.cpp): a shipped scenario by
// file name, smoke.yaml against the scripted firmware (tests/bench/scripted_firmware.cpp), a
// fresh output folder per test process, and a check's result by name.

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "bench/run.hpp"
#include "bench/scenario.hpp"
#include "tests/scratch_dir.hpp"

namespace hil::bench::run_helpers {

inline Scenario shipped(const std::string& name) { return loadScenario(std::string(HIL_SOURCE_DIR "/bench/scenarios/") + name); }

// 5 s of smoke.yaml against hil_scripted_firmware with `args`, a 300 ms lockstep timeout.
inline Scenario scripted(const std::string& args) {
  Scenario s = shipped("smoke.yaml");
  s.duration = SimTime::s(5);
  s.loop.lockstep.step_timeout = std::chrono::milliseconds(300);
  s.firmware = parseFirmwareSpec(std::string("exec:") + HIL_SCRIPTED_FIRMWARE + " {link} " + args);
  return s;
}

// A run's --out folder in this process's scratch folder (tests/scratch_dir.hpp): it does not
// exist yet; the run creates it.
inline std::filesystem::path outDir(const std::string& suite, const std::string& name) {
  const auto d = test_support::ScratchDirs::instance().root(suite) / name;
  std::filesystem::remove_all(d);
  return d;
}

inline const CheckResult& check(const RunResult& r, const std::string& name) {
  for (const CheckResult& c : r.checks)
    if (c.name == name) return c;
  throw std::runtime_error("no check " + name);
}

}  // namespace hil::bench::run_helpers
