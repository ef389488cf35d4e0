#include "bench/recheck.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <span>

#include "bench/actuation.hpp"
#include "bench/catalogue_spec.hpp"
#include "bench/taps/signal_tap.hpp"
#include "bench/truth_log.hpp"
#include "common/error.hpp"
#include "firmware_iface/frame_log.hpp"

namespace hil::bench {
namespace {

// A log's frames by direction, each in time order.
struct LoggedFrames {
  std::vector<fwif::TimedFrame> to_firmware, from_firmware;
  bool foreign = false;  // channels other than b2f/f2b: a capture, not this bench's log
};

// Who sends each of the catalogue's messages, by (id, extended).
std::map<std::pair<std::uint32_t, bool>, fwif::Direction> sendersOf(const fwif::Catalogue& catalogue) {
  std::map<std::pair<std::uint32_t, bool>, fwif::Direction> out;
  for (const fwif::GroupInfo& g : fwif::groups())
    if (const fwif::Message* m = catalogue.messageOf(g.group)) out[{m->id, m->extended}] = g.direction;
  return out;
}

// `by_time`: each direction sorted by time (a log without truth; a truth log's stops instead
// take their frames in the log's order).
LoggedFrames readFrames(const std::filesystem::path& path, const fwif::Catalogue& catalogue, bool by_time) {
  const std::vector<fwif::LoggedFrame> lines = fwif::readCandumpLog(path);
  const auto senders = sendersOf(catalogue);
  const std::string b2f(fwif::channelName(fwif::Direction::ToFirmware)), f2b(fwif::channelName(fwif::Direction::FromFirmware));
  LoggedFrames out;
  SimTime first = SimTime::max();
  for (const fwif::LoggedFrame& l : lines) {
    out.foreign = out.foreign || (l.channel != b2f && l.channel != f2b);
    first = std::min(first, l.time);
  }
  for (const fwif::LoggedFrame& l : lines) {
    fwif::Direction d = l.channel == b2f ? fwif::Direction::ToFirmware : fwif::Direction::FromFirmware;
    if (l.channel != b2f && l.channel != f2b) {  // one bus, both directions: the catalogue says who sent it
      const auto it = senders.find({l.frame.id, l.frame.extended});
      d = it == senders.end() ? fwif::Direction::FromFirmware : it->second;
    }
    const SimTime t = out.foreign ? l.time - first : l.time;  // a capture's epoch times count from its first frame
    (d == fwif::Direction::ToFirmware ? out.to_firmware : out.from_firmware).push_back({t, l.frame});
  }
  if (!by_time) return out;
  const auto earlier = [](const fwif::TimedFrame& a, const fwif::TimedFrame& b) { return a.at < b.at; };
  std::stable_sort(out.to_firmware.begin(), out.to_firmware.end(), earlier);
  std::stable_sort(out.from_firmware.begin(), out.from_firmware.end(), earlier);
  return out;
}

// The run again, stop by stop: each stop gets its frames — as many as the truth log says it
// had, in the log's order; without one, those logged since the previous stop — decoded as the
// closed loop decoded them, and goes to the checks and the trajectory.
class Replay {
 public:
  Replay(const Scenario& s, const fwif::Catalogue& catalogue, const std::filesystem::path& frames, bool with_truth, RecordFormats record)
      : catalogue_(catalogue), path_(frames.string()), frames_(readFrames(frames, catalogue, !with_truth)), counted_(with_truth),
        checks_(s.checks.make({catalogue, s.loop.plant, s.loop.sensors}, with_truth)) {
    if (with_truth && record != RecordFormats::None) signals_.emplace(catalogue, SignalTapDef{.keep_frames = wantsMcap(record)});
  }

  // `windows`: the fault windows opened by t (the trajectory marks where each opened).
  void stop(const RecordedStop& st, const BenchLateness* bench, const std::vector<faults::AppliedWindow>* windows, bool apply) {
    const std::span<const fwif::TimedFrame> to = take(frames_.to_firmware, next_to_, st.to_firmware, st.t);
    received_.clear();
    arrived_.clear();
    for (const fwif::TimedFrame& f : take(frames_.from_firmware, next_from_, st.from_firmware, st.t)) {
      received_.push_back(f.frame);
      arrived_.push_back(f.at);
    }
    decodeFirmwareFrames(received_, st.t, arrived_, catalogue_, decoded_, undecodable_, state_);
    if (apply) countCommands(decoded_, state_);
    const Observation o{st.t,   st.truth,  st.events,  decoded_, to,       undecodable_,  received_,
                        state_, st.wakeup, st.latched, bench,    arrived_, st.link_errors};
    for (auto& c : checks_) c->observe(o);
    if (windows != nullptr) {
      if (!trajectory_) trajectory_.emplace(st.truth, *windows);
      trajectory_->observe(o);
    }
    if (signals_) signals_->observe(o);
    ++stops_;
  }

  // Frames logged after the last stop: none when the two logs are of one run.
  std::size_t unread() const {
    return frames_.to_firmware.size() - next_to_ + frames_.from_firmware.size() - next_from_;
  }
  // Every distinct time of the log, in order (the stops of a log without truth).
  std::vector<SimTime> times() const {
    std::vector<SimTime> t;
    for (const auto* v : {&frames_.to_firmware, &frames_.from_firmware})
      for (const fwif::TimedFrame& f : *v) t.push_back(f.at);
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
  }
  bool foreign() const { return frames_.foreign; }
  const std::string& path() const { return path_; }
  std::uint64_t stops() const { return stops_; }

  void finish(SimTime end, bool firmware_failed, RunResult& r) {
    for (auto& c : checks_) r.checks.push_back(c->finish(end, firmware_failed));
  }
  std::optional<SignalRecording> signals() { return signals_ ? std::optional(signals_->take()) : std::nullopt; }
  std::optional<Trajectory> trajectory(const plant::Truth& end) const {
    return trajectory_ ? std::optional(trajectory_->finish(end)) : std::nullopt;
  }

 private:
  // This stop's frames of `v`, from `next` (advanced past them): `count` of them with a truth
  // log, else those up to t.
  std::span<const fwif::TimedFrame> take(const std::vector<fwif::TimedFrame>& v, std::size_t& next, std::uint32_t count,
                                         SimTime t) const {
    std::size_t end = next;
    if (!counted_) {
      while (end < v.size() && v[end].at <= t) ++end;
    } else if (v.size() - next < count) {
      throw ConfigError(path_, "ends before the stop at " + formatSeconds(t) + " of the truth log: are the two logs of one run?");
    } else {
      end = next + count;
    }
    const std::span<const fwif::TimedFrame> out(v.data() + next, end - next);
    next = end;
    return out;
  }

  const fwif::Catalogue& catalogue_;
  std::string path_;
  LoggedFrames frames_;
  bool counted_;
  std::vector<std::unique_ptr<Check>> checks_;
  std::optional<TrajectoryTap> trajectory_;
  std::optional<SignalTap> signals_;
  std::size_t next_to_ = 0, next_from_ = 0;
  std::vector<fwif::CanFrame> received_;
  std::vector<SimTime> arrived_;
  std::vector<DecodedFrame> decoded_;
  std::vector<const fwif::CanFrame*> undecodable_;
  FirmwareState state_;
  std::uint64_t stops_ = 0;
};

// With the run's truth log: its stops, its end, its fault windows and its late spans.
void replayWithTruth(Replay& replay, const std::filesystem::path& truth_path, RunResult& r) {
  TruthLogReader truth(truth_path);
  RecordedStop stop;
  std::uint64_t stops = 0;
  while (truth.next(stop)) ++stops;  // to the end record first: the windows, the late spans, how it ended
  const RecordedEnd end = truth.end();
  truth.rewind();
  const BenchLateness late(end.late);
  std::vector<faults::AppliedWindow> opened;
  for (std::uint64_t i = 0; truth.next(stop); ++i) {
    for (std::size_t w = opened.size(); w < end.fault_windows.size() && end.fault_windows[w].opened <= stop.t; ++w)
      opened.push_back(end.fault_windows[w]);
    const bool failed_stop = end.firmware_failed && i + 1 == stops;  // its commands were not obeyed
    replay.stop(stop, end.late.empty() ? nullptr : &late, &opened, !failed_stop);
  }
  if (const std::size_t n = replay.unread(); n > 0)
    throw ConfigError(replay.path(), std::to_string(n) + " frames after the last stop of " + truth_path.string() +
                                         " (" + (stops == 0 ? "none" : formatSeconds(stop.t)) + "): are the two logs of one run?");
  replay.finish(end.end, end.firmware_failed, r);
  r.reached = end.reached;
  r.fault_windows = end.fault_windows;
  if (auto t = replay.trajectory(end.truth)) r.trajectory = std::move(*t);
  r.signals = replay.signals();
  r.verdict = end.verdict;
  r.reason = end.reason;
}

// Frames alone: a stop at every time in the log, the truth-based checks not judged.
void replayFramesAlone(Replay& replay, RunResult& r) {
  RecordedStop stop;
  for (const SimTime t : replay.times()) {
    stop.t = t;
    replay.stop(stop, nullptr, nullptr, true);
  }
  r.reached = stop.t;
  replay.finish(stop.t, false, r);
}

}  // namespace

std::filesystem::path truthBeside(const std::filesystem::path& frames) {
  const std::filesystem::path p = frames.parent_path() / "truth.bin";
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

RunResult recheckRun(const Scenario& s, const RecheckInput& in) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult r;
  LoadedCatalogue loaded = loadCatalogue(s.catalogue);
  r.dbc = loaded.dbc;
  r.signal_map = loaded.signal_map;
  r.catalogue_hash = loaded.hash;
  r.dbc_warnings = std::move(loaded.warnings);
  const bool with_truth = !in.truth.empty();
  Replay replay(s, loaded.catalogue, in.frames, with_truth, in.record);
  r.record = in.record;
  if (with_truth) replayWithTruth(replay, in.truth, r);
  else replayFramesAlone(replay, r);
  if (r.verdict == Verdict::Pass) judgeChecks(r);
  r.rechecked = in.frames.string() + (with_truth ? " + " + in.truth.string() : " (no truth)") +
                (replay.foreign() ? ", a capture: directions from the catalogue" : "");
  r.firmware = "recorded";
  r.delivery = "recorded";
  r.stops = replay.stops();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace hil::bench
