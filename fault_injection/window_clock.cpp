#include "fault_injection/window_clock.hpp"

namespace hil::faults {

WindowClock::WindowClock(const ScheduleDef& def, Rng rng) : def_(def), rng_(rng) {
  switch (def_.kind) {
    case ScheduleDef::Kind::Window:
    case ScheduleDef::Kind::Periodic: schedule(def_.at); break;
    case ScheduleDef::Kind::Random: schedule(SimTime::seconds(rng_.exponential(def_.rate_per_s))); break;
    case ScheduleDef::Kind::OnEvent:
      if (def_.event == ScheduleDef::Event::TripStart && def_.nth == 1) schedule(def_.at);  // the first trip starts at 0
      break;
  }
}

void WindowClock::schedule(SimTime open) {
  open_ = open;
  SimTime length = def_.duration;
  if (def_.kind == ScheduleDef::Kind::Random) length = SimTime::seconds(rng_.exponential(1.0 / def_.duration.toSeconds()));
  close_ = length == SimTime::max() || open > SimTime::max() - length ? SimTime::max() : open + length;
}

bool WindowClock::advance(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events) {
  if (def_.kind == ScheduleDef::Kind::OnEvent) {
    int seen = 0;
    if (def_.event == ScheduleDef::Event::BallCaptured)
      for (const plant::PlantEvent& e : events) seen += e.kind == plant::EventKind::BallCaptured;
    const bool serving = truth.mechanisms.serve_wheel;
    if (def_.event == ScheduleDef::Event::ServeStart) seen += serving && !serving_;
    if (def_.event == ScheduleDef::Event::TripStart) seen += !serving && serving_;  // a serve ended: the next trip
    serving_ = serving;
    const int offset = def_.event == ScheduleDef::Event::TripStart ? 1 : 0;  // trip 1 began at t = 0
    for (int k = 0; k < seen; ++k)
      if (++events_seen_ + offset == def_.nth && open_ == SimTime::max()) schedule(t + def_.at);
  }
  if (t >= close_ && def_.kind == ScheduleDef::Kind::Periodic) {
    while (t >= close_) schedule(open_ + def_.period);
  } else if (t >= close_ && def_.kind == ScheduleDef::Kind::Random) {
    while (t >= close_) schedule(close_ + SimTime::seconds(rng_.exponential(def_.rate_per_s)));
  }
  active_ = t >= open_ && t < close_;
  return active_;
}

}  // namespace hil::faults
