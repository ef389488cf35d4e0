#pragma once
// A check (an oracle) is a tap: it reads the run stop by stop — what the firmware sent, what it
// was sent, the plant's truth and events — and at the end says pass or fail against its
// budget, with evidence: when, what value, which frame. Checks read; they never change the run.

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench/tap.hpp"
#include "common/sim_time.hpp"
#include "firmware_iface/bench_signals.hpp"
#include "firmware_iface/can_frame.hpp"
#include "plant/events.hpp"
#include "plant/truth.hpp"

namespace hil::fwif {
class Catalogue;
}
namespace hil::plant {
struct PlantDef;
}
namespace hil::sensors {
struct SensorSuiteDef;
}

namespace hil::bench {

struct Evidence {
  SimTime t;
  std::string what;   // "interval 8.000 ms", "serve started 2.31 m from the clearing point"
  std::string frame;  // candump text of the frame concerned, if any
  bool excused = false;  // an inconclusive moment (the bench was late), not a failure
};

// A real-time run's bench can be late itself (descheduled, a slow step); a timing check that
// measured across such a moment cannot blame the firmware: Inconclusive, with that evidence.
// An offline re-check without the run's truth cannot judge a check that compares with it: NotJudged.
enum class CheckStatus : std::uint8_t { Passed, Failed, Inconclusive, NotJudged };
std::string_view toString(CheckStatus s);  // "passed", "failed", "inconclusive", "not judged"

struct CheckResult {
  std::string name;
  CheckStatus status = CheckStatus::Passed;
  std::string budget;                      // what was required, in words
  std::string summary;                     // what was measured, in words
  std::vector<Evidence> evidence;          // the first failures (capped)
  std::map<std::string, double> metrics;   // measured values for the report

  bool passed() const { return status == CheckStatus::Passed; }
  bool failed() const { return status == CheckStatus::Failed; }
};

class Check : public StopTap {
 public:
  // The run ended at `end` (early, or with a firmware failure when `firmware_failed`).
  virtual CheckResult finish(SimTime end, bool firmware_failed) = 0;
};

// A check that cannot judge at all (`why`: "no truth"): it observes nothing and ends NotJudged.
std::unique_ptr<Check> notJudged(std::string name, std::string why);

// What a check may need to know about the run besides its budgets.
struct CheckContext {
  const fwif::Catalogue& catalogue;  // the firmware's messages and their cycle times
  const plant::PlantDef& plant;      // the robot's geometry and limits
  const sensors::SensorSuiteDef& sensors;  // the sensors' rates, noise and calibration (the estimator's yardstick)
};

inline constexpr std::size_t kMaxEvidence = 10;

// True for a MECH_CMD that runs the serve mechanism (feed rod or serve wheel).
inline bool servingCommand(const DecodedFrame& d) {
  const auto m = d.as<fwif::views::MechCmd>();
  return m && (m->feed || m->serve_wheel);
}

// The q-quantile (0..1) of ascending microsecond values, in milliseconds; 0 when there are none.
double quantileMs(const std::vector<std::int64_t>& sorted_us, double q);

// Adds evidence and marks the result failed (keeping at most kMaxEvidence items).
void fail(CheckResult& r, SimTime t, std::string what, const fwif::CanFrame* frame = nullptr);
// Adds evidence and marks a result that has not failed inconclusive: what would have failed it
// was measured while the bench itself was late (`late` says how, from Observation::bench).
void inconclusive(CheckResult& r, SimTime t, const std::string& what, const std::string& late);
// A timing measurement over budget across (since, at]: a failure, unless the bench itself was
// late in that interval (real time, Observation::bench), which makes it inconclusive instead.
void failTiming(CheckResult& r, const Observation& o, SimTime since, SimTime at, const std::string& what,
                const fwif::CanFrame* frame = nullptr);
std::string formatSeconds(SimTime t);  // "12.345 s"

}  // namespace hil::bench
