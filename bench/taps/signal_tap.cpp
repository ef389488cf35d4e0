#include "bench/taps/signal_tap.hpp"

#include <cmath>
#include <limits>

#include "common/units.hpp"

namespace hil::bench {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

struct TruthColumn {
  const char* name;
  const char* unit;
  double (*value)(const Observation& o);
};

double onOff(bool b) { return b ? 1.0 : 0.0; }

// The truth's columns, and the estimate's error against it, in the order they are written.
constexpr TruthColumn kTruthColumns[] = {
    {"truth.x", "m", [](const Observation& o) { return o.truth.chassis.pose.position.x(); }},
    {"truth.y", "m", [](const Observation& o) { return o.truth.chassis.pose.position.y(); }},
    {"truth.heading", "rad", [](const Observation& o) { return o.truth.chassis.pose.heading; }},
    {"truth.speed", "m/s", [](const Observation& o) { return o.truth.chassis.velocity_body.x(); }},
    {"truth.yaw_rate", "rad/s", [](const Observation& o) { return o.truth.chassis.yaw_rate; }},
    {"truth.wheel_left.speed", "rad/s", [](const Observation& o) { return o.truth.wheels[0].speed; }},
    {"truth.wheel_left.target", "rad/s", [](const Observation& o) { return o.truth.wheels[0].target; }},
    {"truth.wheel_right.speed", "rad/s", [](const Observation& o) { return o.truth.wheels[1].speed; }},
    {"truth.wheel_right.target", "rad/s", [](const Observation& o) { return o.truth.wheels[1].target; }},
    {"truth.laser_start", "m", [](const Observation& o) { return o.truth.storage.start_distance; }},
    {"truth.laser_end", "m", [](const Observation& o) { return o.truth.storage.end_distance; }},
    {"truth.storage.aboard", "", [](const Observation& o) { return double(o.truth.storage.aboard()); }},
    {"truth.storage.in_track", "", [](const Observation& o) { return double(o.truth.storage.in_track); }},
    {"truth.storage.collector_blocked", "", [](const Observation& o) { return onOff(o.truth.storage.collector_blocked); }},
    {"truth.brush", "", [](const Observation& o) { return onOff(o.truth.mechanisms.brush); }},
    {"truth.feed", "", [](const Observation& o) { return onOff(o.truth.mechanisms.feed); }},
    {"truth.serve_wheel", "", [](const Observation& o) { return o.truth.mechanisms.serve_wheel_fraction; }},
    {"truth.captured", "", [](const Observation& o) { return double(o.truth.captured); }},
    {"truth.cleared", "", [](const Observation& o) { return double(o.truth.cleared); }},
    {"estimate.error", "m",
     [](const Observation& o) {
       return o.firmware.pose ? std::hypot(o.firmware.pose->x - o.truth.chassis.pose.position.x(),
                                           o.firmware.pose->y - o.truth.chassis.pose.position.y())
                              : kNone;
     }},
    {"estimate.heading_error", "rad",
     [](const Observation& o) {
       return o.firmware.pose ? std::abs(wrapAngle(o.firmware.pose->heading - o.truth.chassis.pose.heading)) : kNone;
     }},
};

// Groups whose latest value says nothing over time: the lockstep handshake and the ball map's
// multiplexed entries (one ball per frame).
bool plotted(fwif::Group g) { return g != fwif::Group::StepDone && g != fwif::Group::LockstepMode && g != fwif::Group::MapBall; }

}  // namespace

std::optional<RecordFormats> recordFormatsNamed(std::string_view name) {
  if (name == "none") return RecordFormats::None;
  if (name == "csv") return RecordFormats::Csv;
  if (name == "mcap") return RecordFormats::Mcap;
  if (name == "all") return RecordFormats::All;
  return std::nullopt;
}

SignalTap::SignalTap(const fwif::Catalogue& catalogue, SignalTapDef def) : def_(def) {
  rec_.columns.push_back({"t", "s"});
  for (const TruthColumn& c : kTruthColumns) rec_.columns.push_back({c.name, c.unit});
  for (const fwif::GroupInfo& g : fwif::groups()) {
    if (g.direction != fwif::Direction::FromFirmware || !plotted(g.group)) continue;
    for (std::size_t slot = 0; slot < g.signals.size(); ++slot) {
      const fwif::Signal* bound = catalogue.signalOf(g.group, slot);
      if (bound == nullptr) continue;  // the user's DBC has no such signal: no column of constants
      rec_.columns.push_back({std::string(g.signals[slot].name), std::string(g.signals[slot].unit),
                              bound->values});
      firmware_slots_.push_back({g.group, slot});
    }
  }
  latest_.assign(firmware_slots_.size(), kNone);
}

void SignalTap::observe(const Observation& o) {
  for (const DecodedFrame& d : o.from_firmware)
    for (std::size_t i = 0; i < firmware_slots_.size(); ++i)
      if (firmware_slots_[i].group == d.group) latest_[i] = d.values[firmware_slots_[i].slot];
  if (def_.keep_frames) {
    for (const fwif::TimedFrame& f : o.to_firmware) keep(std::max(f.at, SimTime::zero()), true, f.frame);
    for (std::size_t i = 0; i < o.received.size(); ++i) keep(o.arrived.empty() ? o.t : o.arrived[i], false, o.received[i]);
  }
  if (o.t >= next_row_) {
    next_row_ = o.t + def_.period;
    sample(o);
  }
  if (o.t >= next_floor_) {
    next_floor_ = o.t + def_.floor_period;
    FloorSnapshot s{o.t, {}};
    for (const plant::FloorBall& b : o.truth.floor) s.balls.push_back(b.position);
    rec_.floor.push_back(std::move(s));
  }
}

void SignalTap::keep(SimTime t, bool to_firmware, const fwif::CanFrame& f) {
  rec_.frames.push_back({t, f.id, static_cast<std::uint32_t>(rec_.frame_bytes.size()), f.len, to_firmware, f.extended, f.fd, f.rtr});
  rec_.frame_bytes.insert(rec_.frame_bytes.end(), f.data.begin(), f.data.begin() + f.len);
}

void SignalTap::sample(const Observation& o) {
  rec_.cells.push_back(o.t.toSeconds());
  for (const TruthColumn& c : kTruthColumns) rec_.cells.push_back(c.value(o));
  rec_.cells.insert(rec_.cells.end(), latest_.begin(), latest_.end());
}

}  // namespace hil::bench
