#include "fault_injection/frame_faults.hpp"

#include <algorithm>

namespace hil::faults {
namespace {

bool hits(const FaultDef& d, const fwif::CanFrame& c) { return d.frame_id == kAllFrames || c.id == d.frame_id; }

template <typename Pred>
void eraseIf(std::vector<fwif::CanFrame>& frames, Pred pred) {
  frames.erase(std::remove_if(frames.begin(), frames.end(), pred), frames.end());
}

void duplicate(ActiveFault& f, std::vector<fwif::CanFrame>& frames) {
  std::vector<fwif::CanFrame> out;
  for (const fwif::CanFrame& c : frames) {
    out.push_back(c);
    if (hits(f.def, c) && f.rng.bernoulli(f.def.probability)) out.push_back(c);
  }
  frames.swap(out);
}

void reorder(ActiveFault& f, std::vector<fwif::CanFrame>& frames) {
  for (std::size_t i = 0; i + 1 < frames.size(); ++i)
    if (hits(f.def, frames[i]) && f.rng.bernoulli(f.def.probability)) std::swap(frames[i], frames[i + 1]), ++i;
}

void corrupt(ActiveFault& f, std::vector<fwif::CanFrame>& frames) {
  for (fwif::CanFrame& c : frames)
    if (hits(f.def, c) && c.len > 0 && f.rng.bernoulli(f.def.probability)) {
      const auto bit = f.rng.below(8ULL * c.len);
      c.data[bit / 8] = static_cast<std::uint8_t>(c.data[bit / 8] ^ (1u << (bit % 8)));
    }
}

}  // namespace

FrameFaults::FrameFaults(FaultSchedule& schedule, Target direction, fwif::CanFrame reset)
    : schedule_(schedule), direction_(direction), reset_(reset) {}

void FrameFaults::releaseHeld(SimTime t, std::vector<fwif::CanFrame>& frames) {
  // Frames held back earlier come first: they were sent before this stop's.
  std::vector<fwif::CanFrame> released;
  for (auto it = held_.begin(); it != held_.end();) {
    if (it->due <= t) {
      released.push_back(it->frame);
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
  if (!released.empty()) frames.insert(frames.begin(), released.begin(), released.end());
}

void FrameFaults::apply(ActiveFault& f, SimTime t, std::vector<fwif::CanFrame>& frames) {
  switch (f.def.mode) {
    case Mode::BusOff: frames.clear(); break;
    case Mode::Drop: eraseIf(frames, [&](const fwif::CanFrame& c) { return hits(f.def, c) && f.rng.bernoulli(f.def.probability); }); break;
    case Mode::Duplicate: duplicate(f, frames); break;
    case Mode::Delay: {
      std::vector<fwif::CanFrame> now;
      for (const fwif::CanFrame& c : frames) {
        if (hits(f.def, c)) held_.push_back({t + f.def.delay, c});
        else now.push_back(c);
      }
      frames.swap(now);
      break;
    }
    case Mode::Reorder: reorder(f, frames); break;
    case Mode::Corrupt: corrupt(f, frames); break;
    default: break;
  }
}

void FrameFaults::frames(SimTime t, std::vector<fwif::CanFrame>& frames) {
  if (schedule_.empty()) return;
  releaseHeld(t, frames);
  for (ActiveFault& f : schedule_.faults())
    if (f.def.target == direction_ && f.active) apply(f, t, frames);
  if (direction_ != Target::ToFirmware) return;
  for (ActiveFault& f : schedule_.faults())
    if (f.def.mode == Mode::Reset && f.active && !f.reset_sent) {
      frames.push_back(reset_);
      f.reset_sent = true;
    }
}

}  // namespace hil::faults
