#pragma once
// The storage track as its two lasers tell it. Start laser: a range below full_range held for
// full_debounce means full (a ball rolling past reads short for ~0.2 s and must not count).
// End laser: a range above empty_range held for empty_debounce means no ball waits at the serve
// entrance. Readings with the out-of-range status are lost returns: they change nothing. The
// start range, once it has held still for full_debounce (balls dropping in from the turntable
// pass the laser), gives the number of balls lying in the track.

#include <cstdint>

#include "firmware/core/elapsed.hpp"

#include "firmware/core/config.hpp"

namespace fw {

class TrackMonitor {
 public:
  explicit TrackMonitor(const StorageConfig& c) : c_(c) {}

  void onStartRange(float range, bool valid, std::uint64_t now_us);
  void onEndRange(float range, bool valid, std::uint64_t now_us);

  bool full(std::uint64_t now_us) const { return short_since_ != kNever && elapsedUs(now_us, short_since_) >= c_.full_debounce_us; }
  bool empty(std::uint64_t now_us) const { return clear_since_ != kNever && elapsedUs(now_us, clear_since_) >= c_.empty_debounce_us; }
  // True when the end laser has given no valid reading for `silence_us` (a dead sensor).
  bool endSilent(std::uint64_t now_us, std::uint64_t silence_us) const { return elapsedUs(now_us, end_valid_us_) > silence_us; }
  // True when its readings have not moved by a millimetre for `still_us`: a live laser's noise
  // (≈ 2 mm) moves every few readings, so this is a stuck one.
  bool endStuck(std::uint64_t now_us, std::uint64_t still_us) const {
    return end_same_since_ != kNever && elapsedUs(now_us, end_same_since_) > still_us;
  }
  // Balls lying in the track by the start laser (0 until it has read, and after emptied()).
  int ballsInTrack() const;
  // A serve has emptied the track: the start laser's last settled count is history. Without
  // this a start laser gone dark would keep the count of the balls just served.
  void emptied() { settled_ = -1.0f; }
  // True when the start range has held still since its last change: no ball is rolling in.
  bool startSettled() const { return settled_ >= 0.0f && settled_ == candidate_; }

 private:
  static constexpr std::uint64_t kNever = ~0ULL;
  StorageConfig c_;
  std::uint64_t short_since_ = kNever;  // start range short since
  std::uint64_t clear_since_ = kNever;  // end range clear since
  std::uint64_t end_valid_us_ = 0;      // last valid end-laser reading
  float end_last_ = -1.0f;              // m, the last valid end range
  std::uint64_t end_same_since_ = kNever;
  float candidate_ = -1.0f;                 // start range being watched for stillness
  std::uint64_t candidate_since_ = 0;
  float settled_ = -1.0f;                   // the last start range that held still
};

}  // namespace fw
