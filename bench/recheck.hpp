#pragma once
// A recorded run judged again, offline (`hilbench check --log`): the scenario's checks, with
// its budgets (the run's, or new ones), over a frame log — this bench's frames.log, or a
// lab's `candump -l` capture of a board on its bus — and the run's truth.bin when there is one.
// Each stop of the truth log gets the frames logged since the previous stop, decoded as the
// run decoded them, so a lockstep run's outputs give the run's own verdicts. Without a truth
// log every distinct timestamp is a stop, and the checks that need the plant's truth say
// "not judged: no truth" instead of passing (the link's protocol errors, which are in no frame
// log, come from the truth log too).
// A capture whose channels are not the bench's b2f/f2b (can0, …) is read by the catalogue:
// a frame of a message the bench sends went to the firmware, any other came from it; its times
// count from its first frame.

#include <filesystem>

#include "bench/run.hpp"
#include "bench/scenario.hpp"

namespace hil::bench {

struct RecheckInput {
  std::filesystem::path frames;  // a candump log
  std::filesystem::path truth;   // the run's truth.bin; empty: none
  RecordFormats record = RecordFormats::None;  // signals over time, as the run records them (needs the truth)
};

// Throws ConfigError naming the file (and line or byte) for an unreadable or malformed log, or
// for logs that cannot be from one run (frames after the truth log's last stop).
RunResult recheckRun(const Scenario& scenario, const RecheckInput& input);

// truth.bin beside `frames` when it is there, else empty.
std::filesystem::path truthBeside(const std::filesystem::path& frames);

}  // namespace hil::bench
