#include "firmware/core/messages.hpp"

#include <cmath>

namespace fw::msg {
namespace {

Frame frame(std::uint32_t id, std::uint8_t len) {
  Frame f;
  f.id = id;
  f.len = len;
  return f;
}

bool is(const Frame& f, std::uint32_t id, std::uint8_t len) { return f.id == id && !f.extended && f.len == len; }

// Rounds value/scale to the nearest raw step and saturates at the field's raw range.
void putScaled(Frame& f, int start, int len, bool is_signed, float scale, float value) {
  // Single precision only (the M4F has no double-precision FPU); fields are at most 16 bits wide,
  // so the bounds and every raw value are exact floats.
  const float lo = is_signed ? -std::ldexp(1.0f, len - 1) : 0.0f;
  const float hi = is_signed ? std::ldexp(1.0f, len - 1) - 1.0f : std::ldexp(1.0f, len) - 1.0f;
  float raw = std::nearbyint(value / scale);
  if (!(raw >= lo)) raw = lo;  // also NaN → the lowest value
  if (raw > hi) raw = hi;
  writeLe(f, start, len, static_cast<std::uint64_t>(static_cast<std::int64_t>(raw)));
}

std::int64_t getSigned(const Frame& f, int start, int len) {
  const std::uint64_t raw = readLe(f, start, len);
  const std::uint64_t sign = 1ULL << (len - 1);
  return static_cast<std::int64_t>(raw ^ sign) - static_cast<std::int64_t>(sign);
}

float getScaled(const Frame& f, int start, int len, bool is_signed, float scale) {
  const float raw = is_signed ? static_cast<float>(getSigned(f, start, len)) : static_cast<float>(readLe(f, start, len));
  return raw * scale;
}

template <typename T>
T getU(const Frame& f, int start, int len) {
  return static_cast<T>(readLe(f, start, len));
}

constexpr float kAccelScale = 0.001f, kGyroScale = 0.0002f, kPixel = 0.25f;

Frame packVector(std::uint32_t id, float scale, const ImuVector& m) {
  Frame f = frame(id, 8);
  putScaled(f, 0, 16, true, scale, m.x);
  putScaled(f, 16, 16, true, scale, m.y);
  putScaled(f, 32, 16, true, scale, m.z);
  writeLe(f, 48, 16, m.counter);
  return f;
}

bool parseVector(const Frame& f, std::uint32_t id, float scale, ImuVector& m) {
  if (!is(f, id, 8)) return false;
  m.x = getScaled(f, 0, 16, true, scale);
  m.y = getScaled(f, 16, 16, true, scale);
  m.z = getScaled(f, 32, 16, true, scale);
  m.counter = getU<std::uint16_t>(f, 48, 16);
  return true;
}

}  // namespace

Frame pack(const BenchControl& m) {
  Frame f = frame(kBenchControlId, 2);
  writeLe(f, 0, 8, static_cast<std::uint8_t>(m.command));
  writeLe(f, 8, 8, static_cast<std::uint8_t>(m.mode));
  return f;
}

Frame pack(const WheelCmd& m) {
  Frame f = frame(kWheelCmdId, 5);
  putScaled(f, 0, 16, true, 0.1f, m.left_rpm);
  putScaled(f, 16, 16, true, 0.1f, m.right_rpm);
  writeLe(f, 32, 8, m.counter);
  return f;
}

Frame pack(const MechCmd& m) {
  Frame f = frame(kMechCmdId, 2);
  writeLe(f, 0, 1, m.brush);
  writeLe(f, 1, 1, m.turntable);
  writeLe(f, 2, 1, m.feed);
  writeLe(f, 3, 1, m.serve_wheel);
  writeLe(f, 8, 8, m.counter);
  return f;
}

Frame pack(const Encoders& m) {
  Frame f = frame(kEncodersId, 8);
  writeLe(f, 0, 32, static_cast<std::uint32_t>(m.left));
  writeLe(f, 32, 32, static_cast<std::uint32_t>(m.right));
  return f;
}

Frame packAccel(const ImuVector& m) { return packVector(kImuAccelId, kAccelScale, m); }
Frame packGyro(const ImuVector& m) { return packVector(kImuGyroId, kGyroScale, m); }

Frame pack(const ImuHeading& m) {
  Frame f = frame(kImuHeadingId, 4);
  putScaled(f, 0, 16, false, 0.0001f, m.heading);
  writeLe(f, 16, 16, m.counter);
  return f;
}

Frame pack(std::uint32_t laser_id, const Laser& m) {
  Frame f = frame(laser_id, 4);
  putScaled(f, 0, 16, false, 0.001f, m.range);
  writeLe(f, 16, 8, static_cast<std::uint8_t>(m.status));
  writeLe(f, 24, 8, m.counter);
  return f;
}

Frame pack(const GnssFix& m) {
  Frame f = frame(kGnssFixId, 8);
  writeLe(f, 0, 32, static_cast<std::uint32_t>(m.lat_e7));
  writeLe(f, 32, 32, static_cast<std::uint32_t>(m.lon_e7));
  return f;
}

Frame pack(const GnssStatus& m) {
  Frame f = frame(kGnssStatusId, 6);
  writeLe(f, 0, 4, static_cast<std::uint8_t>(m.quality));
  writeLe(f, 4, 6, m.satellites);
  putScaled(f, 10, 8, false, 0.1f, m.hdop);
  putScaled(f, 18, 16, true, 0.1f, m.height);
  writeLe(f, 34, 8, m.counter);
  return f;
}

Frame pack(const CameraFrame& m) {
  Frame f = frame(kCameraFrameId, 8);
  writeLe(f, 0, 16, m.frame_counter);
  writeLe(f, 16, 8, m.count);
  writeLe(f, 24, 40, m.exposure_us);
  return f;
}

Frame pack(const CameraDetection& m) {
  Frame f = frame(kCameraDetectionId, 8);
  writeLe(f, 0, 4, m.frame_counter);
  writeLe(f, 4, 4, m.index);
  putScaled(f, 8, 12, false, kPixel, m.u_left);
  putScaled(f, 20, 11, false, kPixel, m.v_left);
  putScaled(f, 31, 12, false, kPixel, m.u_right);
  putScaled(f, 43, 11, false, kPixel, m.v_right);
  putScaled(f, 54, 6, false, 0.5f, m.radius);
  putScaled(f, 60, 4, false, 1.0f / 15.0f, m.confidence);
  return f;
}

Frame pack(const PoseEst& m) {
  Frame f = frame(kPoseEstId, 8);
  putScaled(f, 0, 16, true, 0.001f, m.x);
  putScaled(f, 16, 16, true, 0.001f, m.y);
  putScaled(f, 32, 16, true, 0.0001f, m.heading);
  putScaled(f, 48, 16, true, 0.001f, m.speed);
  return f;
}

Frame pack(const FwState& m) {
  Frame f = frame(kFwStateId, 6);
  writeLe(f, 0, 8, static_cast<std::uint8_t>(m.state));
  writeLe(f, 8, 8, m.heartbeat);
  writeLe(f, 16, 8, m.balls_stored);
  writeLe(f, 24, 8, m.trip);
  writeLe(f, 32, 8, m.balls_remaining);
  writeLe(f, 40, 8, m.flags);
  return f;
}

Frame pack(const LoopTiming& m) {
  Frame f = frame(kLoopTimingId, 8);
  writeLe(f, 0, 16, m.last_us);
  writeLe(f, 16, 16, m.max_us);
  writeLe(f, 32, 16, m.overruns);
  writeLe(f, 48, 16, m.cycles);
  return f;
}

bool parse(const Frame& f, BenchControl& m) {
  if (!is(f, kBenchControlId, 2)) return false;
  m.command = static_cast<Command>(getU<std::uint8_t>(f, 0, 8));
  m.mode = static_cast<Mode>(getU<std::uint8_t>(f, 8, 8));
  return true;
}

bool parse(const Frame& f, WheelCmd& m) {
  if (!is(f, kWheelCmdId, 5)) return false;
  m.left_rpm = getScaled(f, 0, 16, true, 0.1f);
  m.right_rpm = getScaled(f, 16, 16, true, 0.1f);
  m.counter = getU<std::uint8_t>(f, 32, 8);
  return true;
}

bool parse(const Frame& f, MechCmd& m) {
  if (!is(f, kMechCmdId, 2)) return false;
  m.brush = readLe(f, 0, 1) != 0;
  m.turntable = readLe(f, 1, 1) != 0;
  m.feed = readLe(f, 2, 1) != 0;
  m.serve_wheel = readLe(f, 3, 1) != 0;
  m.counter = getU<std::uint8_t>(f, 8, 8);
  return true;
}

bool parse(const Frame& f, Encoders& m) {
  if (!is(f, kEncodersId, 8)) return false;
  m.left = static_cast<std::int32_t>(getSigned(f, 0, 32));
  m.right = static_cast<std::int32_t>(getSigned(f, 32, 32));
  return true;
}

bool parseAccel(const Frame& f, ImuVector& m) { return parseVector(f, kImuAccelId, kAccelScale, m); }
bool parseGyro(const Frame& f, ImuVector& m) { return parseVector(f, kImuGyroId, kGyroScale, m); }

bool parse(const Frame& f, ImuHeading& m) {
  if (!is(f, kImuHeadingId, 4)) return false;
  m.heading = getScaled(f, 0, 16, false, 0.0001f);
  m.counter = getU<std::uint16_t>(f, 16, 16);
  return true;
}

bool parse(const Frame& f, std::uint32_t laser_id, Laser& m) {
  if (!is(f, laser_id, 4)) return false;
  m.range = getScaled(f, 0, 16, false, 0.001f);
  m.status = static_cast<RangeStatus>(getU<std::uint8_t>(f, 16, 8));
  m.counter = getU<std::uint8_t>(f, 24, 8);
  return true;
}

bool parse(const Frame& f, GnssFix& m) {
  if (!is(f, kGnssFixId, 8)) return false;
  m.lat_e7 = static_cast<std::int32_t>(getSigned(f, 0, 32));
  m.lon_e7 = static_cast<std::int32_t>(getSigned(f, 32, 32));
  return true;
}

bool parse(const Frame& f, GnssStatus& m) {
  if (!is(f, kGnssStatusId, 6)) return false;
  m.quality = static_cast<FixQuality>(getU<std::uint8_t>(f, 0, 4));
  m.satellites = getU<std::uint8_t>(f, 4, 6);
  m.hdop = getScaled(f, 10, 8, false, 0.1f);
  m.height = getScaled(f, 18, 16, true, 0.1f);
  m.counter = getU<std::uint8_t>(f, 34, 8);
  return true;
}

bool parse(const Frame& f, CameraFrame& m) {
  if (!is(f, kCameraFrameId, 8)) return false;
  m.frame_counter = getU<std::uint16_t>(f, 0, 16);
  m.count = getU<std::uint8_t>(f, 16, 8);
  m.exposure_us = readLe(f, 24, 40);
  return true;
}

bool parse(const Frame& f, CameraDetection& m) {
  if (!is(f, kCameraDetectionId, 8)) return false;
  m.frame_counter = getU<std::uint8_t>(f, 0, 4);
  m.index = getU<std::uint8_t>(f, 4, 4);
  m.u_left = getScaled(f, 8, 12, false, kPixel);
  m.v_left = getScaled(f, 20, 11, false, kPixel);
  m.u_right = getScaled(f, 31, 12, false, kPixel);
  m.v_right = getScaled(f, 43, 11, false, kPixel);
  m.radius = getScaled(f, 54, 6, false, 0.5f);
  m.confidence = getScaled(f, 60, 4, false, 1.0f / 15.0f);
  return true;
}

bool parse(const Frame& f, PoseEst& m) {
  if (!is(f, kPoseEstId, 8)) return false;
  m.x = getScaled(f, 0, 16, true, 0.001f);
  m.y = getScaled(f, 16, 16, true, 0.001f);
  m.heading = getScaled(f, 32, 16, true, 0.0001f);
  m.speed = getScaled(f, 48, 16, true, 0.001f);
  return true;
}

bool parse(const Frame& f, FwState& m) {
  if (!is(f, kFwStateId, 6)) return false;
  m.state = static_cast<State>(getU<std::uint8_t>(f, 0, 8));
  m.heartbeat = getU<std::uint8_t>(f, 8, 8);
  m.balls_stored = getU<std::uint8_t>(f, 16, 8);
  m.trip = getU<std::uint8_t>(f, 24, 8);
  m.balls_remaining = getU<std::uint8_t>(f, 32, 8);
  m.flags = getU<std::uint8_t>(f, 40, 8);
  return true;
}

bool parse(const Frame& f, LoopTiming& m) {
  if (!is(f, kLoopTimingId, 8)) return false;
  m.last_us = getU<std::uint16_t>(f, 0, 16);
  m.max_us = getU<std::uint16_t>(f, 16, 16);
  m.overruns = getU<std::uint16_t>(f, 32, 16);
  m.cycles = getU<std::uint16_t>(f, 48, 16);
  return true;
}

}  // namespace fw::msg
