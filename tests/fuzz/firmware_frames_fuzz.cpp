// Fuzz target: the reference firmware's inputs, as its lockstep loop takes them on a board —
// any frames, at any times, between SYNCs: the generated parsers (robot_messages.cpp), the
// lockstep loop (40-bit times, TIME_MARKs, the hold, resets) and every part of the core the
// values reach (estimator, ball map, mission, planners). The input is a list of records
// [selector][length | time step][data…]: the selector picks one of the ids the firmware reads
// (or any id), the time step how far the next SYNC lies. Whatever comes, each SYNC gets its
// STEP_DONE and each wheel command stays within the drive's clamp.
#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

#include "firmware/core/firmware.hpp"
#include "firmware/core/lockstep.hpp"
#include "firmware/core/messages.hpp"
#include "firmware/core/run_loops.hpp"
#include "tests/firmware/queue_hal.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace {

constexpr std::uint32_t kInputs[] = {
    fw::msg::Sync::kId,      fw::msg::BenchControl::kId, fw::msg::TimeMark::kId,   fw::msg::Encoders::kId,
    fw::msg::ImuAccel::kId,  fw::msg::ImuGyro::kId,      fw::msg::ImuHeading::kId, fw::msg::LaserStart::kId,
    fw::msg::LaserEnd::kId,  fw::msg::GnssFix::kId,      fw::msg::GnssStatus::kId, fw::msg::CameraFrame::kId,
    fw::msg::CameraDetection::kId};
constexpr std::size_t kInputCount = sizeof kInputs / sizeof kInputs[0];


}  // namespace

namespace hil::fuzz {

// A second of a quiet bench: a SYNC every 5 ms with encoders, IMU and GNSS frames between.
std::vector<std::string> seeds() {
  std::string s;
  for (int i = 0; i < 200; ++i) {
    for (const char sel : {'\3', '\4', '\5', '\6'}) s += std::string{sel, '\10'} + std::string(8, static_cast<char>(i));
    s += std::string{9, static_cast<char>(0x58)} + std::string(8, '\x10');
  }
  return {s, std::string(64, '\xff'), std::string(64, '\0')};
}

}  // namespace hil::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fw::fakes::QueueHal hal;  // static: the firmware's 30 KB live outside the stack, as on the board
  static std::optional<fw::Firmware> firmware;
  static std::optional<fw::LockstepLoop> loop;
  const fw::RobotConfig config;
  hal.rx.clear();
  hal.tx.clear();
  firmware.emplace(config, hal);
  loop.emplace(hal);

  std::uint64_t t = 0;
  int syncs = 0, answered = 0;
  for (std::size_t at = 0; at + 2 <= size;) {
    fw::Frame f;
    const std::uint8_t sel = data[at];
    f.id = sel < 0xF0 ? kInputs[sel % kInputCount] : (std::uint32_t{sel} << 3 | data[at + 1]) & 0x7FF;
    f.len = static_cast<std::uint8_t>(std::min(data[at + 1] & 0x0F, 8));
    const std::uint32_t step_ms = data[at + 1] >> 4;
    at += 2;
    const std::size_t n = std::min<std::size_t>(f.len, size - at);
    std::memcpy(f.data, data + at, n);
    at += n;
    hal.rx.push_back(f);
    std::uint64_t sync_t = 0;
    syncs += fw::parseSync(f, sync_t) ? 1 : 0;
    if (step_ms == 0) continue;
    t += step_ms * 1000;
    hal.rx.push_back(fw::msg::pack(fw::msg::Sync{.time_us = t}));
    ++syncs;
    answered += loop->poll(*firmware);
    if (firmware->resetRequested()) {
      firmware.emplace(config, hal);
      loop->restarted();
    }
  }
  answered += loop->poll(*firmware);
  hil::fuzz::require(answered == syncs, "every SYNC is answered");
  for (const fw::Frame& out : hal.tx) {
    fw::msg::WheelCmd w;
    if (!fw::msg::parse(out, w)) continue;
    hil::fuzz::require(std::fabs(w.left_target_rpm) <= config.drive.max_wheel_rpm + 0.1f &&
                           std::fabs(w.right_target_rpm) <= config.drive.max_wheel_rpm + 0.1f,
                       "a wheel command stays within the drive's clamp whatever the inputs");
  }
  return 0;
}
