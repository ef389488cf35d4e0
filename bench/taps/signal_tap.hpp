#pragma once
// Signals over time, for plotting a run (issue 18): the ground truth and the latest value of
// every signal the firmware reports, sampled every `period` of simulated time into one table
// (signals.csv, the MCAP's /signals); the balls on the floor for the MCAP's scene; and, when
// asked, every CAN frame both ways (the MCAP's /can/... channels). The firmware's columns come
// from the catalogue's groups, so a signal added to robot.dbc gets its column unasked.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "bench/tap.hpp"
#include "firmware_iface/catalogue.hpp"

namespace hil::bench {

// What a run records besides its reports (--record): signals.csv, run.mcap, both or neither.
enum class RecordFormats : std::uint8_t { None, Csv, Mcap, All };
std::optional<RecordFormats> recordFormatsNamed(std::string_view name);  // "none", "csv", "mcap", "all"
inline bool wantsCsv(RecordFormats f) { return f == RecordFormats::Csv || f == RecordFormats::All; }
inline bool wantsMcap(RecordFormats f) { return f == RecordFormats::Mcap || f == RecordFormats::All; }

struct SignalColumn {
  std::string name;  // "truth.x", "wheel_cmd.left_rpm"
  std::string unit;  // "m", "rad/s", "" for a count or a state
  std::map<std::int64_t, std::string> value_names;  // the DBC's value table (a copy: the recording outlives the catalogue)
};

// A frame as the MCAP keeps it: its payload in SignalRecording::frame_bytes (a paper_16_balls
// run has 280 000 frames; a CanFrame's 64-byte array each would be 25 MB).
struct RecordedFrame {
  SimTime t;
  std::uint32_t id = 0;
  std::uint32_t data_at = 0;  // its bytes: frame_bytes[data_at, data_at + len)
  std::uint8_t len = 0;
  bool to_firmware = false, extended = false, fd = false, rtr = false;
};

struct FloorSnapshot {
  SimTime t;
  std::vector<Eigen::Vector2d> balls;  // m
};

struct SignalRecording {
  std::vector<SignalColumn> columns;  // columns[0] is the time, "t" in s
  std::vector<double> cells;          // row-major, columns.size() per row; NaN: no value yet
  std::vector<FloorSnapshot> floor;   // every `floor_period`
  std::vector<RecordedFrame> frames;  // empty unless kept
  std::vector<std::uint8_t> frame_bytes;
  std::size_t rows() const { return columns.empty() ? 0 : cells.size() / columns.size(); }
  double at(std::size_t row, std::size_t column) const { return cells[row * columns.size() + column]; }
};

struct SignalTapDef {
  SimTime period = SimTime::ms(20);        // a row every 20 ms of simulated time (50 Hz)
  SimTime floor_period = SimTime::ms(200);  // the balls on the floor every 200 ms
  bool keep_frames = false;                 // every CAN frame both ways (the MCAP needs them)
};

class SignalTap final : public StopTap {
 public:
  SignalTap(const fwif::Catalogue& catalogue, SignalTapDef def);
  void observe(const Observation& o) override;
  SignalRecording take() { return std::move(rec_); }

 private:
  struct FirmwareSlot {
    fwif::Group group;
    std::size_t slot;
  };
  void sample(const Observation& o);
  void keep(SimTime t, bool to_firmware, const fwif::CanFrame& f);
  SignalTapDef def_;
  std::vector<FirmwareSlot> firmware_slots_;  // the firmware columns, after the truth's
  std::vector<double> latest_;                // their latest values (NaN until the first frame)
  SignalRecording rec_;
  SimTime next_row_, next_floor_;
};

}  // namespace hil::bench
