#include "firmware/core/firmware.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "firmware/core/lockstep.hpp"
#include "firmware/core/run_loops.hpp"
#include "firmware/core/stereo_locator.hpp"
#include "tests/firmware/queue_hal.hpp"

namespace fw {
namespace {

using fakes::QueueHal;

Frame sync(std::uint64_t t) { return msg::pack(msg::Sync{.time_us = t}); }
Frame mark(std::uint64_t t) { return msg::pack(msg::TimeMark{.time_us = t}); }

TEST(Firmware, SendsEachReportAtItsCatalogueCycleTime) {
  QueueHal hal;
  Firmware fw(RobotConfig{}, hal);
  LockstepLoop loop(hal);
  for (std::uint64_t t = 0; t < 1000000; t += 5000) {  // 1 s of 5 ms stops
    hal.rx.push_back(sync(t));
    ASSERT_EQ(loop.poll(fw), 1);
  }
  std::map<std::uint32_t, int> count;
  std::uint32_t steps = 0;
  for (const Frame& f : hal.tx) {
    ++count[f.id];
    if (msg::StepDone done; msg::parse(f, done)) {
      ++steps;
      EXPECT_EQ(done.next_wakeup_us, 5000u);  // wake again in one cycle
    }
  }
  EXPECT_EQ(steps, 200u);
  EXPECT_EQ(count[msg::WheelCmd::kId], 200);    // 5 ms
  EXPECT_EQ(count[msg::MechCmd::kId], 50);      // 20 ms
  EXPECT_EQ(count[msg::PoseEst::kId], 50);      // 20 ms
  EXPECT_EQ(count[msg::FwState::kId], 10);      // 100 ms
  EXPECT_EQ(count[msg::LoopTiming::kId], 10);   // 100 ms
  EXPECT_EQ(count[msg::KernelTiming::kId], 10); // 100 ms, with LOOP_TIMING
  EXPECT_EQ(count[msg::MapBall::kId], 50);      // 20 ms, with POSE_EST
  EXPECT_EQ(fw.cyclesRun(), 200u);
}

TEST(Firmware, WheelCommandsStayWithinTheDriveAccelerationLimits) {
  QueueHal hal;
  const RobotConfig config;
  Firmware fw(config, hal);
  LockstepLoop loop(hal);
  float last_omega = 0.0f, peak_omega = 0.0f;
  const float k = 2.0f * 3.14159265f * config.drive.wheel_radius / 60.0f;  // rpm → m/s
  for (std::uint64_t t = 0; t < 4000000; t += 5000) {  // boot, then the scan turn starts
    if (t % 100000 == 0) {
      hal.rx.push_back(msg::pack(msg::GnssFix{.latitude_raw = config.nav.origin_lat_e7, .longitude_raw = config.nav.origin_lon_e7}));
      hal.rx.push_back(msg::pack(msg::ImuHeading{.heading = 0.0f}));
    }
    hal.rx.push_back(sync(t));
    hal.tx.clear();
    loop.poll(fw);
    for (const Frame& f : hal.tx) {
      msg::WheelCmd w;
      if (!msg::parse(f, w)) continue;
      const float omega = (w.right_target_rpm - w.left_target_rpm) * k / config.drive.track_width;
      EXPECT_LE(std::fabs(omega - last_omega), config.drive.max_yaw_accel * 0.005f + 0.004f) << "at " << t << " us";
      peak_omega = std::fmax(peak_omega, std::fabs(omega));
      last_omega = omega;
    }
  }
  EXPECT_EQ(fw.mission().state(), msg::State::Scan);
  EXPECT_NEAR(peak_omega, config.mission.scan_rate, 0.01f);  // the ramp reached the scan rate
}

// A stereo pair the locator takes for a floor ball: the left pixel given, the right one in the
// middle of the row's span that passes the disparity gate.
msg::CameraDetection floorBall(const RobotConfig& config, std::uint8_t index, float u_left, float v) {
  const StereoLocator locator(config.camera, config.storage.ball_radius);
  float first = -1.0f, last = -1.0f;
  for (float u = u_left; u > u_left - 200.0f; u -= 0.25f) {
    if (!locator.locate(u_left, v, u, v).ok) continue;
    if (first < 0.0f) first = u;
    last = u;
  }
  EXPECT_GE(last, 0.0f) << "no right pixel for (" << u_left << ", " << v << ")";
  return {.index = index, .u_left = u_left, .v_left = v, .u_right = 0.5f * (first + last), .v_right = v, .radius = 8.0f, .confidence = 1.0f};
}

TEST(Firmware, SendsEveryBallMapEntryInTurnWithItsPositionSightingsAndConfirmation) {
  QueueHal hal;
  const RobotConfig config;
  Firmware fw(config, hal);
  LockstepLoop loop(hal);
  std::vector<msg::MapBall> sent;
  std::uint16_t frame_counter = 0;
  for (std::uint64_t t = 0; t < 2500000; t += 5000) {
    if (t % 100000 == 0) {  // standing at the clearing point
      hal.rx.push_back(msg::pack(msg::GnssFix{.latitude_raw = config.nav.origin_lat_e7, .longitude_raw = config.nav.origin_lon_e7}));
      hal.rx.push_back(msg::pack(msg::ImuHeading{.heading = 0.0f}));
    }
    if (t >= 1500000 && t < 1700000 && t % 35000 == 0) {  // six camera frames of two balls
      const std::uint8_t fc = static_cast<std::uint8_t>(frame_counter & 0xF);
      hal.rx.push_back(msg::pack(msg::CameraFrame{.frame_counter = frame_counter++, .count = 2, .exposure_time_us = t}));
      for (msg::CameraDetection d : {floorBall(config, 0, 200.0f, 150.0f), floorBall(config, 1, 450.0f, 120.0f)}) {
        d.frame_counter = fc;
        hal.rx.push_back(msg::pack(d));
      }
    }
    hal.rx.push_back(sync(t));
    hal.tx.clear();
    loop.poll(fw);
    for (const Frame& f : hal.tx)
      if (msg::MapBall m; msg::parse(f, m)) sent.push_back(m);
  }
  ASSERT_EQ(fw.map().size(), 2);
  ASSERT_EQ(sent.size(), 125u);  // every 20 ms
  EXPECT_EQ(sent.front().count, 0);  // empty before the first frame
  int tentative = 0;
  for (const msg::MapBall& m : sent) {
    if (m.count == 0) continue;
    EXPECT_EQ(m.confirmed, m.sightings >= BallMapDef{}.confirm_sightings) << "sightings " << int(m.sightings);
    tentative += m.confirmed ? 0 : 1;
  }
  EXPECT_GT(tentative, 0);
  const msg::MapBall& a = sent[sent.size() - 2];
  const msg::MapBall& b = sent.back();
  EXPECT_EQ(a.index + b.index, 1);  // both entries, in turn
  for (const msg::MapBall* m : {&a, &b}) {
    const MappedBall& entry = fw.map()[m->index];
    EXPECT_EQ(m->count, 2);
    EXPECT_TRUE(m->confirmed);
    EXPECT_EQ(m->sightings, 6);
    EXPECT_NEAR(m->x, entry.p.x, 5e-4f);
    EXPECT_NEAR(m->y, entry.p.y, 5e-4f);
    EXPECT_NEAR(m->age, 0.8f, 0.051f);  // last seen at 1.68 s, reported at about 2.48 s
  }
}

TEST(Firmware, HeartbeatCountsAndLoopAndKernelTimingReportTheMeasuredCycle) {
  QueueHal hal;
  Firmware fw(RobotConfig{}, hal);
  LockstepLoop loop(hal);
  for (std::uint64_t t = 0; t < 500000; t += 5000) {
    hal.rx.push_back(sync(t));
    loop.poll(fw);
  }
  std::vector<int> beats;
  msg::LoopTiming timing;
  msg::KernelTiming kernels;
  int kernel_reports = 0;
  for (const Frame& f : hal.tx) {
    msg::FwState s;
    if (msg::parse(f, s)) beats.push_back(s.heartbeat);
    msg::parse(f, timing);
    if (msg::parse(f, kernels)) ++kernel_reports;
  }
  ASSERT_EQ(beats.size(), 5u);
  for (std::size_t i = 0; i < beats.size(); ++i) EXPECT_EQ(beats[i], static_cast<int>(i));
  // Counter reads come 1.5 µs apart: the loop spans three of those steps (the estimator step's two
  // reads lie inside it), 4.5 µs truncated; the estimator step one. Nothing steered yet (Scan).
  EXPECT_EQ(timing.last_loop_us, 4);
  EXPECT_EQ(timing.overruns, 0);
  EXPECT_GT(timing.cycle_count, 0);
  EXPECT_EQ(kernel_reports, 5);  // with each LOOP_TIMING, every 100 ms
  EXPECT_EQ(kernels.estimator_last_cycles, 1500);
  EXPECT_EQ(kernels.estimator_max_cycles, 1500);
  EXPECT_EQ(kernels.network_last_cycles, 0);
  EXPECT_EQ(kernels.network_max_cycles, 0);
}

TEST(Firmware, HandlesInputsSentBeforeASyncAsArrivedAtItsTime) {
  QueueHal hal;
  Firmware fw(RobotConfig{}, hal);
  LockstepLoop loop(hal);
  // Encoders 5 ms apart, delivered just before each SYNC: 10 counts per 5 ms is a known speed.
  const float metres_per_count = 2.0f * 3.14159265f * 0.05f / 1320.0f;
  for (int k = 0; k < 400; ++k) {
    const std::uint64_t t = static_cast<std::uint64_t>(k) * 5000;
    hal.rx.push_back(msg::pack(msg::Encoders{.left_count = 10 * k, .right_count = 10 * k}));
    hal.rx.push_back(sync(t));
    loop.poll(fw);
  }
  EXPECT_NEAR(fw.estimator().speed(), 10.0f * metres_per_count / 0.005f, 1e-4f);
}

TEST(Firmware, CountsFramesItCannotUseWithoutStopping) {
  QueueHal hal;
  Firmware fw(RobotConfig{}, hal);
  LockstepLoop loop(hal);
  Frame unknown;
  unknown.id = 0x5A5;
  unknown.len = 8;
  Frame short_encoders = msg::pack(msg::Encoders{.left_count = 1, .right_count = 2});
  short_encoders.len = 3;
  msg::CameraDetection orphan;  // a detection without its CAMERA_FRAME
  hal.rx.push_back(unknown);
  hal.rx.push_back(short_encoders);
  hal.rx.push_back(msg::pack(orphan));
  hal.rx.push_back(sync(0));
  EXPECT_EQ(loop.poll(fw), 1);
  EXPECT_EQ(fw.counters().unknown_frames, 1u);
  EXPECT_EQ(fw.counters().bad_frames, 2u);
}

TEST(Firmware, AsksForAResetOnTheBenchsCommand) {
  QueueHal hal;
  Firmware fw(RobotConfig{}, hal);
  fw.handle(msg::pack(msg::BenchControl{.command = msg::Command::Reset, .mode = msg::BenchControl::Mode::Lockstep}), 0);
  EXPECT_TRUE(fw.resetRequested());
}

TEST(FreeRunLoop, KeepsTheRealTimeBenchsClockOffsetFromItsTimeMarksWithoutJumpingItsOwn) {
  QueueHal hal;
  Firmware fw(RobotConfig{}, hal);
  FreeRunLoop loop(hal);
  hal.now_us = 250000;  // booted 250 ms before the bench's t = 0
  loop.poll(fw);
  EXPECT_EQ(loop.benchOffset(), 0);
  hal.rx.push_back(mark(0));
  loop.poll(fw);
  EXPECT_EQ(loop.benchOffset(), -250000);
  hal.now_us = 1250100;  // the bench's second mark, read 100 µs after it went
  hal.rx.push_back(mark(1000000));
  loop.poll(fw);
  EXPECT_EQ(loop.benchOffset(), -250100);
  // Past 2^40 µs the 40-bit mark wraps; the offset does not.
  const std::uint64_t wrap = std::uint64_t{1} << 40;
  hal.now_us = wrap + 250100 + 7;
  hal.rx.push_back(mark(7));
  loop.poll(fw);
  EXPECT_EQ(loop.benchOffset(), -250100);
}

TEST(LockstepLoop, UnwrapsThe40BitSyncTime) {
  QueueHal hal;
  Firmware fw(RobotConfig{}, hal);
  LockstepLoop loop(hal);
  const std::uint64_t wrap = 1ULL << 40;
  hal.rx.push_back(sync(wrap - 5000));
  loop.poll(fw);
  hal.rx.push_back(sync(0));  // the next stop, after the wrap
  loop.poll(fw);
  EXPECT_EQ(loop.now(), wrap);
}

TEST(LockstepLoop, DeclaresItsDeliveryOnceBeforeItsFirstStepDone) {
  for (const auto delivery : {LockstepLoop::Delivery::Latched, LockstepLoop::Delivery::Exact}) {
    QueueHal hal;
    Firmware fw(RobotConfig{}, hal);
    LockstepLoop loop(hal, delivery);
    hal.rx.push_back(sync(0));
    ASSERT_EQ(loop.poll(fw), 1);
    ASSERT_GE(hal.tx.size(), 2u);
    msg::LockstepMode declared;
    ASSERT_TRUE(msg::parse(hal.tx[hal.tx.size() - 2], declared));
    EXPECT_EQ(declared.delivery, delivery);
    msg::StepDone done;
    EXPECT_TRUE(msg::parse(hal.tx.back(), done));
    hal.tx.clear();
    hal.rx.push_back(sync(5000));
    ASSERT_EQ(loop.poll(fw), 1);
    for (const Frame& f : hal.tx) EXPECT_NE(f.id, msg::LockstepMode::kId) << "declared twice";
  }
}

// Inputs at their own times over 3 s: encoders every 1 ms, the gyro every 5 ms (2 ms after the
// cycle), GNSS and heading every 100 ms (3 ms after it), as the bench publishes them.
std::vector<Frame> inputsAt(std::uint64_t t_us, const RobotConfig& config) {
  std::vector<Frame> in;
  const std::int32_t counts = static_cast<std::int32_t>(t_us / 1000) * 3;  // a steady forward speed
  in.push_back(msg::pack(msg::Encoders{.left_count = counts, .right_count = counts}));
  if (t_us % 5000 == 2000) in.push_back(msg::pack(msg::ImuGyro{.gyro_z = 0.01f}));
  if (t_us % 100000 == 3000) {
    in.push_back(msg::pack(msg::GnssFix{.latitude_raw = config.nav.origin_lat_e7, .longitude_raw = config.nav.origin_lon_e7}));
    in.push_back(msg::pack(msg::ImuHeading{.heading = 0.0f}));
  }
  return in;
}

std::vector<Frame> withoutStepDones(const std::vector<Frame>& tx) {
  std::vector<Frame> out;
  for (const Frame& f : tx)
    if (f.id != msg::StepDone::kId) out.push_back(f);
  return out;
}

TEST(LockstepLoop, LatchedInputsHandledAtTheirMarksGiveTheFramesOfExactDelivery) {
  const RobotConfig config;
  QueueHal exact_hal, latched_hal;
  Firmware exact_fw(config, exact_hal), latched_fw(config, latched_hal);
  LockstepLoop exact(exact_hal), latched(latched_hal);
  constexpr std::uint64_t kEnd = 3000000, kCycle = 5000;
  // Exact: a stop at every publish time, the inputs just before its SYNC.
  for (std::uint64_t t = 0; t <= kEnd; t += 1000) {
    for (const Frame& f : inputsAt(t, config)) exact_hal.rx.push_back(f);
    if (t % kCycle == 0 || !inputsAt(t, config).empty()) exact_hal.rx.push_back(sync(t));
    exact.poll(exact_fw);
  }
  // Latched: a stop every cycle, each publish time's inputs after their TIME_MARK.
  for (std::uint64_t c = 0; c <= kEnd; c += kCycle) {
    for (std::uint64_t t = c == 0 ? 0 : c - kCycle + 1000; t <= c; t += 1000) {
      latched_hal.rx.push_back(mark(t));
      for (const Frame& f : inputsAt(t, config)) latched_hal.rx.push_back(f);
    }
    latched_hal.rx.push_back(sync(c));
    latched.poll(latched_fw);
  }
  const std::vector<Frame> a = withoutStepDones(exact_hal.tx), b = withoutStepDones(latched_hal.tx);
  ASSERT_GT(a.size(), 600u);  // a WHEEL_CMD per cycle and the reports
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].id, b[i].id) << "frame " << i;
    ASSERT_EQ(0, std::memcmp(a[i].data, b[i].data, 8)) << "frame " << i << ", id 0x" << std::hex << a[i].id;
  }
  EXPECT_TRUE(latched_fw.estimator().started());
  EXPECT_GT(latched_fw.estimator().speed(), 0.1f);
  EXPECT_EQ(latched.overflows(), 0u);
}

}  // namespace
}  // namespace fw
