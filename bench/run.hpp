#pragma once
// One bench run of a scenario: attaches the firmware (bench/firmware_attachment.hpp), builds the
// closed loop with the scenario's faults at its boundaries, registers the taps — the checks,
// the trajectory, the frame log and the truth log (what `hilbench check --log` judges again),
// the progress line and the end conditions (Standby for a while, an interrupt) — runs to the
// scenario's duration, an end condition or a firmware failure, and returns the verdict with
// its evidence.

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/checks/check.hpp"
#include "bench/realtime_pacer.hpp"
#include "bench/scenario.hpp"
#include "bench/taps/signal_tap.hpp"
#include "bench/taps/trajectory_tap.hpp"
#include "bench/verdict.hpp"
#include "fault_injection/fault_schedule.hpp"

namespace hil::bench {

struct RunResult {
  Verdict verdict = Verdict::Pass;
  std::string reason;                // why, in one line
  std::vector<CheckResult> checks;
  SimTime reached;                   // simulated time the run got to
  double wall_seconds = 0.0;
  std::uint64_t stops = 0;
  std::string delivery;              // how the inputs went, and why: "latched (declared by the firmware)"
  std::uint64_t time_marks = 0;      // TIME_MARKs sent (latched delivery)
  std::string link;                  // the link's URL
  fwif::TransportStats link_stats;   // what went over it, the lockstep frames included
  std::string firmware;              // what ran, in words
  std::uint64_t firmware_hash = 0;   // FNV-1a of the firmware's executable (the bench's own, in-process)
  std::string dbc, signal_map;       // the catalogue the run spoke, in words
  std::uint64_t catalogue_hash = 0;  // FNV-1a of the DBC's text, then the map's
  std::vector<std::string> dbc_warnings;  // irregularities the DBC reader tolerated, file:line:column
  Trajectory trajectory;
  std::vector<faults::AppliedWindow> fault_windows;  // every fault window that opened
  struct Nmea {
    std::string port;                             // what a reader opened
    std::uint64_t written = 0, dropped = 0;       // sentences
    std::uint64_t damaged = 0;                    // sentences a fault (gnss garbage) damaged
  };
  std::optional<Nmea> nmea;                       // the GNSS's NMEA output, when the scenario had one
  std::optional<BenchTiming> bench_timing;        // a realtime run: the bench's own lateness
  std::string rechecked;                          // an offline re-check: what it judged ("frames.log + truth.bin"); empty for a run
  std::string command;                            // the command line that ran it (report.json), set by the CLI
  std::string started_utc;                        // when it started, ISO 8601 UTC ("2026-12-22T13:05:50Z")
  RecordFormats record = RecordFormats::None;     // what writeReports writes from `signals`
  std::optional<SignalRecording> signals;         // the run's signals over time, when recorded
};

struct RunOptions {
  std::filesystem::path out;   // reports and logs go here (created); empty: no files
  bool progress = false;       // a progress line on stderr
  RecordFormats record = RecordFormats::Csv;  // signals.csv, run.mcap, both or none (needs `out`)
  // Frame logs besides frames.log (simulated time, always): frames.wall.log (candump, wall
  // time), frames.pcapng (Wireshark), frames.asc (Vector ASC); the last two at the run's wall
  // start plus simulated time.
  struct TraceLogs {
    bool candump_wall = false, pcapng = false, asc = false;
  } logs;
  const volatile std::sig_atomic_t* interrupted = nullptr;  // non-zero (a signal handler's flag): end early
};

// Throws ConfigError when the scenario cannot run as given (a firmware that cannot start, a
// link that cannot open); everything the firmware does wrong is in the result.
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

// The verdict of a run that reached its end, from its checks: Fail when one failed (the reason
// names them), else Inconclusive when one could not judge because the bench was late, else
// Pass; checks not judged (an offline re-check without truth) are named, and do not pass.
void judgeChecks(RunResult& r);

}  // namespace hil::bench
