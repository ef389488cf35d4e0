// The oracles that judge the firmware against the bench's own knowledge: the reference route,
// the state the firmware reports, the storage, the serve mechanism, the commands' acceleration,
// its wake-up requests and stillness. Each passes good behaviour and fails the bug it exists for.
#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "bench/checks/check_list.hpp"
#include "bench/reference_route.hpp"
#include "tests/bench/check_feed.hpp"

namespace hil::bench {
namespace {

using fwif::Group;
using test_feed::Feed;
using test_feed::mentions;

// The true optimum by brute force: every visiting order, each cut into trips at its best.
double exhaustiveOptimum(const std::vector<Eigen::Vector2d>& balls, int capacity) {
  std::vector<int> order(balls.size());
  std::iota(order.begin(), order.end(), 0);
  double best = 1e300;
  do {
    const std::size_t n = order.size();
    std::vector<double> cost(n + 1, 1e300);
    cost[0] = 0.0;
    for (std::size_t j = 1; j <= n; ++j)
      for (std::size_t i = j >= static_cast<std::size_t>(capacity) ? j - capacity : 0; i < j; ++i) {
        std::vector<std::vector<int>> trip{{order.begin() + static_cast<long>(i), order.begin() + static_cast<long>(j)}};
        cost[j] = std::min(cost[j], cost[i] + routeLength(balls, Eigen::Vector2d::Zero(), trip));
      }
    best = std::min(best, cost[n]);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(ReferenceRoute, VisitsEveryBallOnceWithinCapacityAndMatchesExhaustiveSearchOnSmallFields) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-5.0, 5.0);
  int exact = 0;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Eigen::Vector2d> balls(7);
    for (Eigen::Vector2d& b : balls) b = {coord(rng), coord(rng)};
    const ReferenceRoute r = referenceRoute(balls, Eigen::Vector2d::Zero(), 3);
    std::vector<int> seen;
    for (const std::vector<int>& trip : r.trips) {
      EXPECT_LE(trip.size(), 3u);
      seen.insert(seen.end(), trip.begin(), trip.end());
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
    EXPECT_NEAR(r.length, routeLength(balls, Eigen::Vector2d::Zero(), r.trips), 1e-9);
    const double optimum = exhaustiveOptimum(balls, 3);
    EXPECT_GE(r.length, optimum - 1e-9);
    EXPECT_LE(r.length, 1.05 * optimum) << "trial " << trial;
    exact += r.length <= optimum + 1e-9;
  }
  EXPECT_GE(exact, 9) << "the reference should find the optimum on most small fields";
}

TEST(ReferenceRoute, RejectsACapacityBelowOne) {
  const std::vector<Eigen::Vector2d> balls{{1.0, 0.0}};
  EXPECT_THROW(referenceRoute(balls, Eigen::Vector2d::Zero(), 0), std::invalid_argument);
}

// Four balls on a square, collected in one trip in the given order, then served.
CheckResult routeOfOrder(const std::vector<int>& order) {
  Feed f;
  auto c = makeCheck(RouteCheckDef{}, f.context());
  const std::vector<Eigen::Vector2d> at{{2, 0}, {2, 2}, {0, 2}, {1, 1}};
  for (std::size_t k = 0; k < at.size(); ++k) f.truth.floor.push_back({static_cast<plant::BallId>(k), at[k]});
  f.at(*c, SimTime::zero());
  SimTime t = SimTime::s(1);
  for (int k : order) {
    f.events.push_back({.time = t, .kind = plant::EventKind::BallCaptured, .ball = static_cast<plant::BallId>(k), .where = at[k]});
    f.at(*c, t);
    t += SimTime::s(1);
  }
  f.truth.floor.clear();
  f.add(Group::MechCmd, {0, 1, 1, 1, 0});
  f.at(*c, t);
  return c->finish(t, false);
}

TEST(Checks, RoutePassesTheShortestOrderAndFailsAZigZagThroughTheSameBalls) {
  const CheckResult good = routeOfOrder({0, 3, 1, 2});
  EXPECT_TRUE(good.passed()) << good.summary;
  EXPECT_NEAR(good.metrics.at("order_ratio"), 1.0, 1e-9);
  const CheckResult bad = routeOfOrder({3, 0, 2, 1});  // crosses the field twice
  EXPECT_FALSE(bad.passed()) << bad.summary;
  EXPECT_TRUE(mentions(bad, "its trips in their best order"));
}

TEST(Checks, RouteSaysNotJudgedWithoutBalls) {
  Feed f;
  auto c = makeCheck(RouteCheckDef{}, f.context());
  f.at(*c, SimTime::zero());
  const CheckResult r = c->finish(SimTime::s(1), false);
  EXPECT_TRUE(r.passed());
  EXPECT_NE(r.summary.find("not judged"), std::string::npos);
}

// FW_STATE: State, Heartbeat, BallsStored, Trip, BallsRemaining, Flags.
void report(Feed& f, Check& c, SimTime t, double state, double stored, double remaining) {
  f.add(Group::FwState, {state, 0, stored, 0, remaining, 0});
  f.at(c, t);
}

TEST(Checks, StateFailsBallsRemainingOnAnEmptyFloorAndAStoredCountTheTrackDisproves) {
  Feed f;
  auto c = makeCheck(StateCheckDef{}, f.context());
  f.truth.storage.in_track = 8;
  for (int k = 0; k < 200; ++k) report(f, *c, SimTime::ms(100 * k), 5 /* Return */, k < 100 ? 8 : 3, 8);
  const CheckResult r = c->finish(SimTime::s(20), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "BallsRemaining 8 but 0 balls on the floor"));
  EXPECT_TRUE(mentions(r, "BallsStored 3 but 8 balls in the robot, 8 of them in the track"));
}

TEST(Checks, StatePassesACountThatLagsWithinItsDebounceAndFailsNoStandbyOnAClearField) {
  Feed f;
  auto c = makeCheck(StateCheckDef{}, f.context());
  f.truth.storage.in_track = 2;
  report(f, *c, SimTime::s(0), 4, 1, 0);  // one ball still rolling down: lags by one for 1 s
  report(f, *c, SimTime::s(1), 4, 2, 0);
  f.truth.storage.in_track = 0;
  for (int s = 2; s <= 200; ++s) report(f, *c, SimTime::s(s), 2 /* Scan */, 0, 0);
  const CheckResult r = c->finish(SimTime::s(200), false);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.evidence.size(), 1u) << r.evidence[0].what;
  EXPECT_TRUE(mentions(r, "no Standby in the 198.0 s after the field was clear"));
}

TEST(Checks, StateSaysStandbyIsNotJudgedWhenTheRunEndsTooSoon) {
  Feed f;
  auto c = makeCheck(StateCheckDef{}, f.context());
  for (int s = 0; s <= 30; ++s) report(f, *c, SimTime::s(s), 2, 0, 0);
  const CheckResult r = c->finish(SimTime::s(30), false);
  EXPECT_TRUE(r.passed());
  EXPECT_NE(r.summary.find("Standby not judged"), std::string::npos) << r.summary;
}

TEST(Checks, StorageFailsABallTheFullStorageRefused) {
  Feed f;
  auto c = makeCheck(StorageCheckDef{}, f.context());
  f.truth.storage.in_track = 8;
  f.events.push_back({.time = SimTime::s(3), .kind = plant::EventKind::BallRefused, .ball = 4, .where = {1.0, 2.0}});
  f.at(*c, SimTime::s(3));
  const CheckResult r = c->finish(SimTime::s(4), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "the brush met ball 4 at (1.00, 2.00) with the storage full (8 of 8 in the track"));
  EXPECT_EQ(r.metrics.at("track_fills"), 1.0);
}

// The track fills at 10 s; the ball the brush takes at 12 s has no room: the evidence names it
// and how long the track had been full.
TEST(Checks, StorageFailsABallTakenIntoAFullTrackNamingItAndHowLongTheTrackHadBeenFull) {
  Feed f;
  auto c = makeCheck(StorageCheckDef{}, f.context());
  f.truth.storage.in_track = 7;
  f.at(*c, SimTime::s(9));
  f.truth.storage.in_track = 8;
  f.at(*c, SimTime::s(10));
  EXPECT_TRUE(c->finish(SimTime::s(10), false).passed());
  f.truth.storage.in_turntable = 1;
  f.events.push_back({.time = SimTime::s(12), .kind = plant::EventKind::BallCaptured, .ball = 6, .where = {1.5, 2.0}});
  f.at(*c, SimTime::s(12));
  const CheckResult r = c->finish(SimTime::s(13), false);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(mentions(r, "9 balls aboard, 1 more than the track holds (8 in the track, 1 on the turntable, 0 on the ramp); the brush "
                          "took ball 6 at (1.50, 2.00), 2.00 s after the track filled"));
  EXPECT_EQ(r.metrics.at("overfills"), 1.0);
}

TEST(Checks, StorageFailsMoreBallsAboardThanTheTrackHoldsOncePerEpisode) {
  Feed f;
  auto c = makeCheck(StorageCheckDef{}, f.context());
  f.truth.storage.in_track = 7;
  f.truth.storage.in_turntable = 1;  // 8: what the track holds
  f.at(*c, SimTime::s(1));
  EXPECT_TRUE(c->finish(SimTime::s(1), false).passed());
  f.truth.storage.in_collector = 2;
  f.at(*c, SimTime::s(2));
  f.at(*c, SimTime::s(3));  // the same episode: no second item
  const CheckResult r = c->finish(SimTime::s(4), false);
  EXPECT_FALSE(r.passed());
  ASSERT_EQ(r.evidence.size(), 1u);
  EXPECT_EQ(r.evidence[0].t, SimTime::s(2));
  EXPECT_TRUE(mentions(r, "10 balls aboard, 2 more than the track holds (7 in the track, 1 on the turntable, 2 on the ramp)"));
  EXPECT_EQ(r.metrics.at("stored_max"), 10.0);
}

// A serve: one ball waits in the channel for the friction wheel while the turntable refills the
// track to 8. That ball has left the storage; nothing is overfilled.
TEST(Checks, StorageCountsNoBallInTheServeChannelAgainstTheTrack) {
  Feed f;
  auto c = makeCheck(StorageCheckDef{}, f.context());
  f.truth.storage.in_track = 8;
  f.truth.storage.in_channel = 1;
  f.at(*c, SimTime::s(1));
  const CheckResult r = c->finish(SimTime::s(2), false);
  EXPECT_TRUE(r.passed()) << (r.evidence.empty() ? r.summary : r.evidence[0].what);
  EXPECT_EQ(r.metrics.at("stored_max"), 8.0);
}

TEST(Checks, ServeFailsAFeedIntoAServeWheelNotYetAtSpeed) {
  Feed f;
  auto c = makeCheck(ServeCheckDef{}, f.context());
  f.truth.storage.in_track = 8;
  f.truth.mechanisms = {.brush = false, .turntable = true, .feed = true, .serve_wheel = true, .serve_wheel_fraction = 0.2};
  f.add(Group::MechCmd, {0, 1, 1, 1, 0});
  f.at(*c, SimTime::s(1));
  const CheckResult r = c->finish(SimTime::s(2), false);
  EXPECT_TRUE(mentions(r, "feed rod running with the serve wheel at 20 % of its speed"));
}

TEST(Checks, CommandsFailAForwardSpeedStepBeyondTheAccelerationBudget) {
  Feed f;
  auto c = makeCheck(CommandCheckDef{}, f.context());
  f.add(Group::WheelCmd, {20.0, 20.0, 0});
  f.at(*c, SimTime::ms(0));
  f.add(Group::WheelCmd, {150.0, 150.0, 0});  // +0.68 m/s in 5 ms, with no turn
  f.at(*c, SimTime::ms(5));
  const CheckResult r = c->finish(SimTime::ms(5), false);
  EXPECT_TRUE(mentions(r, "forward acceleration"));
  EXPECT_FALSE(mentions(r, "angular acceleration"));
}

TEST(Checks, CyclesFailAFirmwareThatAsksToSleepPastItsNextMotorCommand) {
  Feed f;
  auto c = makeCheck(CycleCheckDef{}, f.context());
  f.add(Group::WheelCmd, {20.0, 20.0, 0});
  f.wakeup = SimTime::ms(5);
  f.at(*c, SimTime::ms(0));
  f.add(Group::WheelCmd, {20.0, 20.0, 0});
  f.wakeup = SimTime::ms(15);  // its next WHEEL_CMD is due at 10 ms
  f.at(*c, SimTime::ms(5));
  const CheckResult r = c->finish(SimTime::ms(10), false);
  EXPECT_TRUE(mentions(r, "asked to run next at 0.015 s, after its next WHEEL_CMD is due at 0.010 s"));
  EXPECT_EQ(r.metrics.at("late_wakeups"), 1.0);
}

TEST(Checks, SafetyFailsTurningInPlaceAfterStandby) {
  Feed f;
  auto c = makeCheck(SafetyCheckDef{}, f.context());
  f.truth.chassis.yaw_rate = 0.5;
  for (int k = 0; k <= 30; ++k) report(f, *c, SimTime::ms(100 * k), 7 /* Standby */, 0, 0);
  const CheckResult r = c->finish(SimTime::s(3), false);
  EXPECT_TRUE(mentions(r, "turning at 0.500 rad/s after Standby"));
}

}  // namespace
}  // namespace hil::bench
