#include "fault_injection/fault_schedule.hpp"

#include <cmath>

#include "common/units.hpp"

namespace hil::faults {

FaultSchedule::FaultSchedule(const std::vector<FaultDef>& faults, std::uint64_t seed) {
  faults_.reserve(faults.size());
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const std::string stream = "fault." + std::to_string(i);
    faults_.push_back({faults[i], WindowClock(faults[i].schedule, Rng::stream(seed, stream + ".schedule")),
                       Rng::stream(seed, stream), Rng::stream(seed, stream + ".line")});
    if (faults_.back().def.name.empty())
      faults_.back().def.name = std::string(toString(faults[i].target)) + "." + std::string(toString(faults[i].mode));
  }
  window_of_.assign(faults_.size(), 0);
}

void FaultSchedule::afterStep(SimTime t, const plant::Truth& truth, std::span<const plant::PlantEvent> events) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    ActiveFault& f = faults_[i];
    const bool now = f.clock.advance(t, truth, events);
    if (now && !f.active) {
      window_of_[i] = windows_.size();
      windows_.push_back({f.def.name, t});
      f.samples = 0;
      f.reset_sent = false;
      // Drawn for every fault at every opening, whatever its mode: the stream's order never
      // depends on the mode.
      const double a = f.rng.uniform(0.0, 2.0 * kPi);
      f.jump = f.def.magnitude * Eigen::Vector2d{std::cos(a), std::sin(a)};
    } else if (!now && f.active) {
      windows_[window_of_[i]].closed = t;
    }
    f.active = now;
  }
}

}  // namespace hil::faults
