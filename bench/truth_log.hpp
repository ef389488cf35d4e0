#pragma once
// truth.bin: what a run leaves beside frames.log so that `hilbench check --log` can judge it
// again offline with the truth-based checks too — every stop's time, the firmware's wake-up
// request and the delivery, the plant's whole truth and its events; at the end how the run
// ended (the time, a firmware failure, the loop's verdict), the final truth, the fault windows
// and the bench's late spans (real time). The writer is a tap; the reader gives the stops back
// in order (bench/recheck.hpp pairs them with the logged frames).
//
// Binary, little-endian, versioned: "HILTRUTH" u32 version, then records, each a u8 tag —
//   'S' stop: i64 t, i64 wakeup, u8 latched, u32 frames to, u32 frames from, u64 link errors so
//             far, u8 mask, the truth's groups in the mask, u32 n, n events
//   'E' end:  i64 end, i64 reached, u8 firmware_failed, u8 verdict, str reason, all groups,
//             u32 n, n fault windows, u32 n, n late spans
// A truth group (chassis, wheels, storage, …) unchanged since the previous stop is not repeated:
// a robot at rest costs 30 bytes a stop. Every field is listed once (truth_log.cpp's visitors),
// for writing and reading alike.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/realtime_pacer.hpp"
#include "bench/tap.hpp"
#include "bench/verdict.hpp"
#include "fault_injection/fault_schedule.hpp"
#include "plant/truth.hpp"

namespace hil::bench {

inline constexpr std::uint32_t kTruthLogVersion = 1;

struct RecordedStop {
  SimTime t;
  SimTime wakeup = SimTime::max();
  bool latched = false;
  // The frames frames.log has of this stop, in each direction (in real time a frame that
  // arrived late still belongs to the stop that read it, whatever its time).
  std::uint32_t to_firmware = 0, from_firmware = 0;
  std::uint64_t link_errors = 0;  // the link's protocol errors so far (they are in no frame log)
  plant::Truth truth;
  std::vector<plant::PlantEvent> events;
};

struct RecordedEnd {
  SimTime end;                  // the time the checks were finished at
  SimTime reached;              // the last time the firmware reached
  bool firmware_failed = false;
  Verdict verdict = Verdict::Pass;  // the loop's, before the checks (a hang, a crash)
  std::string reason;               // with a verdict other than Pass
  plant::Truth truth;               // at `end`
  std::vector<faults::AppliedWindow> fault_windows;
  std::vector<BenchLateness::Span> late;  // real time: where the bench itself was late
};

class TruthLogWriter final : public StopTap {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  explicit TruthLogWriter(const std::filesystem::path& path);
  ~TruthLogWriter() override;
  void observe(const Observation& o) override;
  // Writes the end record and closes the file; false when any write failed (a full disk).
  bool finish(const RecordedEnd& end);

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::vector<std::string> last_;  // each group's bytes at the previous stop
  std::string record_, group_;
  bool ok_ = true;
};

class TruthLogReader {
 public:
  // Reads the whole file; throws ConfigError naming the file (and the byte) when it is not a
  // truth log of this version.
  explicit TruthLogReader(const std::filesystem::path& path);
  // The next stop, in order; false once the end record is reached (end() is then valid). Throws
  // ConfigError "FILE: byte N: …" on a truncated or malformed record.
  bool next(RecordedStop& stop);
  const RecordedEnd& end() const { return end_; }
  // Back to the first stop (after reading ahead to the end record).
  void rewind();

 private:
  std::string path_, bytes_;
  std::size_t first_ = 0, at_ = 0;  // the first record; the next
  plant::Truth truth_;  // groups not repeated carry over
  RecordedEnd end_;
};

}  // namespace hil::bench
