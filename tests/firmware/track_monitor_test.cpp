#include "firmware/core/track_monitor.hpp"

#include <gtest/gtest.h>

namespace fw {
namespace {

constexpr std::uint64_t kMs = 1000;

// m, the start laser's range with `balls` lying in the track.
float rangeWith(const StorageConfig& c, float balls) {
  const float d = 2.0f * c.ball_radius;
  return static_cast<float>(c.track_capacity) * d + c.start_gap - balls * d;
}

TEST(TrackMonitor, SaysFullOnlyAfterTheRangeStaysShortForTheDebounce) {
  const StorageConfig c;
  TrackMonitor m(c);
  std::uint64_t t = 0;
  for (; t < 300 * kMs; t += 20 * kMs) m.onStartRange(0.01f, true, t);
  EXPECT_FALSE(m.full(t));
  for (; t < 500 * kMs; t += 20 * kMs) m.onStartRange(0.01f, true, t);
  EXPECT_TRUE(m.full(t));
}

TEST(TrackMonitor, ABallRollingPastTheStartLaserIsNotFull) {
  const StorageConfig c;
  TrackMonitor m(c);
  std::uint64_t t = 0;
  for (int k = 0; k < 50; ++k, t += 20 * kMs) {
    const bool passing = k >= 10 && k < 20;  // 200 ms short, then the ball has rolled on
    m.onStartRange(passing ? 0.005f : 0.21f, true, t);
    EXPECT_FALSE(m.full(t)) << "at " << t / kMs << " ms";
  }
}

TEST(TrackMonitor, LostReturnsChangeNothing) {
  const StorageConfig c;
  TrackMonitor m(c);
  std::uint64_t t = 0;
  for (; t < 600 * kMs; t += 20 * kMs) m.onStartRange((t / kMs) % 100 == 0 ? 1.2f : 0.01f, (t / kMs) % 100 != 0, t);
  EXPECT_TRUE(m.full(t));
}

TEST(TrackMonitor, SaysEmptyAfterTheEndLaserStaysClear) {
  const StorageConfig c;
  TrackMonitor m(c);
  std::uint64_t t = 0;
  for (; t < 1000 * kMs; t += 20 * kMs) m.onEndRange(0.002f, true, t);
  EXPECT_FALSE(m.empty(t));
  const std::uint64_t cleared = t;
  for (; t < cleared + c.empty_debounce_us - 20 * kMs; t += 20 * kMs) m.onEndRange(0.33f, true, t);
  EXPECT_FALSE(m.empty(t));
  for (; t < cleared + c.empty_debounce_us + 40 * kMs; t += 20 * kMs) m.onEndRange(0.33f, true, t);
  EXPECT_TRUE(m.empty(t));
}

TEST(TrackMonitor, TellsAStuckEndLaserFromALiveOneByItsNoise) {
  const StorageConfig c;
  TrackMonitor live(c), stuck(c);
  std::uint64_t t = 0;
  for (int k = 0; k < 150; ++k, t += 20 * kMs) {
    live.onEndRange(0.003f + 0.001f * static_cast<float>(k % 3), true, t);  // noise of a couple of mm
    stuck.onEndRange(0.003f, true, t);
  }
  EXPECT_FALSE(live.endStuck(t, 1500 * kMs));
  EXPECT_TRUE(stuck.endStuck(t, 1500 * kMs));
  EXPECT_FALSE(stuck.endSilent(t, 1000 * kMs));
  EXPECT_TRUE(stuck.endSilent(t + 2000 * kMs, 1000 * kMs));
}

TEST(TrackMonitor, CountsTheBallsLyingInTheTrackOnceTheReadingSettles) {
  const StorageConfig c;
  TrackMonitor m(c);
  std::uint64_t t = 0;
  for (; t < 200 * kMs; t += 20 * kMs) m.onStartRange(rangeWith(c, 3), true, t);
  EXPECT_EQ(m.ballsInTrack(), 0);  // not settled yet
  for (; t < 600 * kMs; t += 20 * kMs) m.onStartRange(rangeWith(c, 3) + 0.002f, true, t);
  EXPECT_EQ(m.ballsInTrack(), 3);
  for (; t < 700 * kMs; t += 20 * kMs) m.onStartRange(0.0f, true, t);  // one dropping in
  EXPECT_EQ(m.ballsInTrack(), 3);
}

TEST(TrackMonitor, AnEmptiedTrackCountsNoBallsUntilADarkStartLaserReadsAgain) {
  const StorageConfig c;
  TrackMonitor m(c);
  std::uint64_t t = 0;
  for (; t < 600 * kMs; t += 20 * kMs) m.onStartRange(rangeWith(c, 7), true, t);
  ASSERT_EQ(m.ballsInTrack(), 7);
  m.emptied();  // served, with the start laser dark from here on
  for (; t < 2000 * kMs; t += 20 * kMs) m.onStartRange(0.0f, false, t);
  EXPECT_EQ(m.ballsInTrack(), 0);
  EXPECT_FALSE(m.startSettled());
  for (; t < 2600 * kMs; t += 20 * kMs) m.onStartRange(rangeWith(c, 2), true, t);  // back, two balls in
  EXPECT_EQ(m.ballsInTrack(), 2);
}

}  // namespace
}  // namespace fw
