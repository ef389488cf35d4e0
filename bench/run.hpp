#pragma once
// One bench run of a scenario: builds the plant, the sensors, the link and the firmware (the
// in-process reference firmware, or a program started with the link URL), runs the closed loop
// feeding every stop to the checks, ends at the scenario's duration, a while after the firmware
// reports Standby, or at a firmware failure, and returns the verdict with its evidence.

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/checks/check.hpp"
#include "bench/scenario.hpp"
#include "fault_injection/injector.hpp"

namespace hil::bench {

enum class Verdict : std::uint8_t {
  Pass,   // every check passed
  Fail,   // a check failed
  Hang,   // the firmware stopped answering (no STEP_DONE within the lockstep timeout)
  Crash,  // the firmware went away (its process exited, the link closed)
  Error,  // the bench's own infrastructure failed
};
std::string_view toString(Verdict v);
int exitStatus(Verdict v);  // 0 pass, 1 fail/hang/crash, 3 error

// What the trajectory picture draws.
struct Trajectory {
  std::vector<Eigen::Vector2d> truth, estimate;  // m, sampled every 100 ms
  std::vector<Eigen::Vector2d> balls_at_start, captures, serve_starts, fault_starts;
  Eigen::Vector2d final_position{0.0, 0.0};
  double final_heading = 0.0;
};

struct RunResult {
  Verdict verdict = Verdict::Pass;
  std::string reason;                // why, in one line
  std::vector<CheckResult> checks;
  SimTime reached;                   // simulated time the run got to
  double wall_seconds = 0.0;
  std::uint64_t stops = 0;
  std::string firmware;              // what ran, in words
  std::uint64_t firmware_hash = 0;   // FNV-1a of the firmware's executable (the bench's own, in-process)
  Trajectory trajectory;
  std::vector<faults::AppliedWindow> fault_windows;  // every fault window that opened
};

struct RunOptions {
  std::filesystem::path out;   // reports and logs go here (created); empty: no files
  bool progress = false;       // a progress line on stderr
  const volatile std::sig_atomic_t* interrupted = nullptr;  // non-zero (a signal handler's flag): end early
};

// Throws ConfigError when the scenario cannot run as given (a firmware that cannot start, a
// link that cannot open); everything the firmware does wrong is in the result.
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace hil::bench
