#pragma once
// A fault, as data: what it hits (a sensor stream, the frames of the link, an actuator, the
// firmware), how (the mode and its parameters), and when (the schedule). Definitions are
// validated before a run: an unknown target, a mode the target does not support or an impossible
// parameter is a ConfigError naming the key, never a fault silently ignored.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "common/sim_time.hpp"

namespace hil::faults {

enum class Target : std::uint8_t {
  Camera, Gnss, Encoders, Imu, StartLaser, EndLaser,  // sensor streams
  ToFirmware, FromFirmware,                           // frames of the link
  LeftWheel, RightWheel, Collector, ServeMechanism,   // actuators
  Firmware,
};

enum class Mode : std::uint8_t {
  Dropout,       // no samples
  Stuck,         // the last value before the window, repeated
  Noise,         // added white noise, σ = magnitude (the stream's units)
  Bias,          // added constant, magnitude
  Drift,         // added magnitude × seconds since the window opened
  Delay,         // published (sensors) or delivered (frames) `delay` late
  Rate,          // only every keep_every-th sample
  Garbage,       // values drawn at random over the stream's range
  Intermittent,  // dropouts switching on and off every `period`
  Ghosts,        // camera: magnitude extra false detections per frame
  Misses,        // camera: each detection lost with `probability`
  Jump,          // GNSS: a step of magnitude metres in a random direction (multipath)
  FixLoss,       // GNSS: fixes keep coming with quality "no fix"
  Slip,          // encoders: the wheel's counts advance by (1 − magnitude) of the truth
  Drop,          // frames: each (of frame_id, or all) lost with `probability`
  Duplicate,     // frames: each sent twice with `probability`
  Corrupt,       // frames: one random payload bit flipped with `probability`
  BusOff,        // frames: all lost
  Stall,         // wheel: its target forced to 0
  Weaken,        // wheel: its target scaled by magnitude (0..1)
  Jam,           // collector: the brush does not run; serve mechanism: the feed rod does not
  Reset,         // firmware: BENCH_CONTROL Reset when the window opens
  Reorder,       // frames: each swapped with the next one with `probability`
};

std::string_view toString(Target t);
std::string_view toString(Mode m);
std::optional<Target> targetNamed(std::string_view name);
std::optional<Mode> modeNamed(std::string_view name);
bool supports(Target t, Mode m);
// The names as files write them, indexed by the enumerations' values.
std::span<const std::string_view> targetNames();
std::span<const std::string_view> modeNames();

struct ScheduleDef {
  enum class Kind : std::uint8_t { Window, Periodic, Random, OnEvent };
  enum class Event : std::uint8_t { ServeStart, BallCaptured, TripStart };
  Kind kind = Kind::Window;
  SimTime at;                            // Window: opens; Periodic: first opening
  SimTime duration = SimTime::max();     // each window's length; max: to the end of the run
  SimTime period;                        // Periodic: between openings
  double rate_per_s = 0.0;               // Random: Poisson rate of openings
  Event event = Event::ServeStart;       // OnEvent: opens `at` after the nth such event
  int nth = 1;

  // Its keys sit in the fault's own map; the key given sets the kind (the last of every,
  // rate_per_s and on, when more are).
  template <class A>
  void describe(A& a) {
    a.field("at", at, "", "a window opens (every: the first; on: the delay after the event)");
    a.field("for", duration, "", "each window's length; none: to the end of the run");
    if (a.field("every", period, "", "given: periodic, this long between openings")) kind = Kind::Periodic;
    if (a.field("rate_per_s", rate_per_s, "1/s", "given: random, Poisson openings (for: their mean length)"))
      kind = Kind::Random;
    if (a.choice("on", event, eventNames(), "given: serve_start, ball_captured or trip_start; the nth opens it"))
      kind = Kind::OnEvent;
    a.field("nth", nth, "", "on: which event");
  }
  static std::span<const std::string_view> eventNames();

  void validate(const std::string& at_key) const;
};

inline constexpr std::uint32_t kAllFrames = 0xFFFFFFFF;

struct FaultDef {
  std::string name;          // in reports; default "target.mode"
  Target target = Target::Gnss;
  Mode mode = Mode::Dropout;
  ScheduleDef schedule;
  double magnitude = 0.0;    // Noise/Bias/Drift/Ghosts/Jump/Slip/Weaken, in the stream's units
  double probability = 1.0;  // Misses/Drop/Duplicate/Corrupt
  SimTime delay;             // Delay
  SimTime period = SimTime::ms(500);  // Intermittent: on/off half-period
  int keep_every = 2;        // Rate
  std::uint32_t frame_id = kAllFrames;  // frame faults: one identifier, or all

  // The keys of each `faults` entry (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("name", name, "", "in reports; default target.mode");
    a.choice("target", target, targetNames(), "what it hits (table below)");
    a.required("target");
    a.choice("mode", mode, modeNames(), "how (table below)");
    a.required("mode");
    schedule.describe(a);
    a.field("magnitude", magnitude, "", "noise, bias, drift, ghosts, jump, slip, weaken; in the stream's units");
    a.field("probability", probability, "", "misses, drop, duplicate, corrupt, reorder");
    a.field("delay", delay, "", "delay: how late samples or frames arrive");
    a.field("period", period, "", "intermittent: on/off half-period");
    a.field("keep_every", keep_every, "", "rate: only every keep_every-th sample");
    a.field("frame_id", frame_id, "", "frame faults: one CAN identifier (0xFFFFFFFF: all)");
  }

  void validate(const std::string& at_key) const;
};

// Validates every fault of a list, each at `at`[i] ("faults[2].mode"); throws ConfigError.
void validate(std::span<const FaultDef> faults, const std::string& at = "faults");

}  // namespace hil::faults
