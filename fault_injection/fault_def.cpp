#include "fault_injection/fault_def.hpp"

#include <array>
#include <cmath>

#include "common/error.hpp"

namespace hil::faults {
namespace {

constexpr std::array<std::string_view, 13> kTargets = {"camera", "gnss", "encoders", "imu", "start_laser", "end_laser",
                                                       "to_firmware", "from_firmware", "left_wheel", "right_wheel",
                                                       "collector", "serve", "firmware"};
constexpr std::array<std::string_view, 23> kModes = {"dropout", "stuck", "noise", "bias", "drift", "delay", "rate", "garbage",
                                                     "intermittent", "ghosts", "misses", "jump", "fix_loss", "slip", "drop",
                                                     "duplicate", "corrupt", "bus_off", "stall", "weaken", "jam", "reset",
                                                     "reorder"};

constexpr std::array<std::string_view, 3> kEvents = {"serve_start", "ball_captured", "trip_start"};

bool isSensor(Target t) { return t <= Target::EndLaser; }
bool isFrames(Target t) { return t == Target::ToFirmware || t == Target::FromFirmware; }

}  // namespace

std::string_view toString(Target t) { return kTargets[static_cast<std::size_t>(t)]; }
std::string_view toString(Mode m) { return kModes[static_cast<std::size_t>(m)]; }

std::span<const std::string_view> targetNames() { return kTargets; }
std::span<const std::string_view> modeNames() { return kModes; }
std::span<const std::string_view> ScheduleDef::eventNames() { return kEvents; }

std::optional<Target> targetNamed(std::string_view name) {
  for (std::size_t i = 0; i < kTargets.size(); ++i)
    if (kTargets[i] == name) return static_cast<Target>(i);
  return std::nullopt;
}

std::optional<Mode> modeNamed(std::string_view name) {
  for (std::size_t i = 0; i < kModes.size(); ++i)
    if (kModes[i] == name) return static_cast<Mode>(i);
  return std::nullopt;
}

bool supports(Target t, Mode m) {
  switch (m) {
    case Mode::Delay: return isSensor(t) || isFrames(t);
    case Mode::Dropout: case Mode::Stuck: case Mode::Rate: case Mode::Intermittent:
      return isSensor(t);
    case Mode::Noise: return isSensor(t);
    case Mode::Bias: case Mode::Drift: case Mode::Garbage: return isSensor(t) && t != Target::Camera;
    case Mode::Ghosts: case Mode::Misses: return t == Target::Camera;
    case Mode::Jump: case Mode::FixLoss: return t == Target::Gnss;
    case Mode::Slip: return t == Target::Encoders;
    case Mode::Drop: case Mode::Duplicate: case Mode::Corrupt: case Mode::BusOff: case Mode::Reorder: return isFrames(t);
    case Mode::Stall: case Mode::Weaken: return t == Target::LeftWheel || t == Target::RightWheel;
    case Mode::Jam: return t == Target::Collector || t == Target::ServeMechanism;
    case Mode::Reset: return t == Target::Firmware;
  }
  return false;
}

void ScheduleDef::validate(const std::string& at_key) const {
  const Validator v(at_key);
  v.check(at >= SimTime::zero(), "at", "must be >= 0");
  v.check(duration > SimTime::zero(), "for", "must be > 0");
  if (kind == Kind::Periodic) v.check(period > SimTime::zero(), "every", "must be > 0");
  if (kind == Kind::Periodic && duration != SimTime::max())
    v.check(duration <= period, "for", "a periodic window cannot be longer than its period");
  if (kind == Kind::Random) v.check(rate_per_s > 0.0 && rate_per_s <= 1000.0, "rate_per_s", "must be in (0, 1000]", rate_per_s);
  if (kind == Kind::Random) v.check(duration != SimTime::max(), "for", "random windows need a mean length ('for')");
  if (kind == Kind::OnEvent) v.check(nth >= 1, "nth", "must be >= 1", nth);
}

void FaultDef::validate(const std::string& at_key) const {
  const Validator v(at_key);
  if (!supports(target, mode))
    throw ConfigError(v.path("mode"), "'" + std::string(toString(mode)) + "' is not a fault of '" + std::string(toString(target)) + "'");
  schedule.validate(v.path("schedule"));
  v.check(std::isfinite(magnitude), "magnitude", "must be finite");
  v.check(probability >= 0.0 && probability <= 1.0, "probability", "must be in [0, 1]", probability);
  if (mode == Mode::Noise || mode == Mode::Ghosts) v.check(magnitude >= 0.0, "magnitude", "must be >= 0", magnitude);
  if (mode == Mode::Slip || mode == Mode::Weaken) v.check(magnitude >= 0.0 && magnitude <= 1.0, "magnitude", "must be in [0, 1]", magnitude);
  if (mode == Mode::Ghosts) v.check(magnitude <= 16.0, "magnitude", "at most 16 ghosts per frame", magnitude);
  if (mode == Mode::Delay) v.check(delay > SimTime::zero() && delay <= SimTime::s(60), "delay", "must be in (0, 60 s]");
  if (mode == Mode::Intermittent) v.check(period > SimTime::zero(), "period", "must be > 0");
  if (mode == Mode::Rate) v.check(keep_every >= 2 && keep_every <= 10000, "keep_every", "must be in [2, 10000]", keep_every);
  v.check(frame_id == kAllFrames || frame_id <= 0x1FFFFFFF, "frame_id", "must be a CAN identifier");
}

void validate(std::span<const FaultDef> faults, const std::string& at) {
  for (std::size_t i = 0; i < faults.size(); ++i) faults[i].validate(at + "[" + std::to_string(i) + "]");
}

}  // namespace hil::faults
