#pragma once
// A run's verdict — one name for one failure from the run loop to the report, the campaign
// database and the command line's exit status.

#include <cstdint>
#include <optional>
#include <string_view>

namespace hil::bench {

enum class Verdict : std::uint8_t {
  Pass,   // every check passed
  Fail,   // a check failed
  Hang,   // the firmware stopped answering (no STEP_DONE within the lockstep timeout)
  Crash,  // the firmware went away (its process exited, the link closed)
  Error,  // the bench's own infrastructure failed
  Inconclusive,  // no check failed, but a timing check could not judge: the bench itself was late (real time)
};

std::string_view toString(Verdict v);
std::optional<Verdict> verdictNamed(std::string_view name);
int exitStatus(Verdict v);  // 0 pass, 1 fail/hang/crash, 3 error, 4 inconclusive (2: bad input, before a run)

}  // namespace hil::bench
