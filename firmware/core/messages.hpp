#pragma once
// Packing and parsing of every robot.dbc message the firmware sends or reads, written against
// firmware_iface/robot.dbc by hand (never by calling the bench's codec: the two implementations
// check each other in tests/firmware/messages_test.cpp). Values are physical, in the DBC's units;
// packing rounds to the signal's resolution and saturates at its range. Parsing checks the id
// and the length and returns false for any other frame. SYNC and STEP_DONE are in lockstep.hpp.

#include <cstdint>

#include "firmware/core/frame.hpp"

namespace fw::msg {

inline constexpr std::uint32_t kBenchControlId = 0x011;
inline constexpr std::uint32_t kWheelCmdId = 0x080;
inline constexpr std::uint32_t kMechCmdId = 0x081;
inline constexpr std::uint32_t kEncodersId = 0x100;
inline constexpr std::uint32_t kImuAccelId = 0x110;
inline constexpr std::uint32_t kImuGyroId = 0x111;
inline constexpr std::uint32_t kImuHeadingId = 0x112;
inline constexpr std::uint32_t kLaserStartId = 0x120;
inline constexpr std::uint32_t kLaserEndId = 0x121;
inline constexpr std::uint32_t kGnssFixId = 0x180;
inline constexpr std::uint32_t kGnssStatusId = 0x181;
inline constexpr std::uint32_t kCameraFrameId = 0x200;
inline constexpr std::uint32_t kCameraDetectionId = 0x201;
inline constexpr std::uint32_t kPoseEstId = 0x300;
inline constexpr std::uint32_t kFwStateId = 0x310;
inline constexpr std::uint32_t kLoopTimingId = 0x320;

enum class Command : std::uint8_t { None = 0, Start = 1, Stop = 2, Reset = 3 };
enum class Mode : std::uint8_t { Lockstep = 0, RealTime = 1 };
struct BenchControl {
  Command command = Command::None;
  Mode mode = Mode::Lockstep;
};

struct WheelCmd {
  float left_rpm = 0.0f;   // rpm, 0.1 rpm resolution
  float right_rpm = 0.0f;
  std::uint8_t counter = 0;
};

struct MechCmd {
  bool brush = false, turntable = false, feed = false, serve_wheel = false;
  std::uint8_t counter = 0;
};

struct Encoders {
  std::int32_t left = 0;  // cumulative counts, wrapping at 32 bits
  std::int32_t right = 0;
};

struct ImuVector {       // IMU_ACCEL (m/s², 0.001) or IMU_GYRO (rad/s, 0.0002)
  float x = 0.0f, y = 0.0f, z = 0.0f;
  std::uint16_t counter = 0;
};

struct ImuHeading {
  float heading = 0.0f;  // rad in [0, 2π), clockwise from magnetic north
  std::uint16_t counter = 0;
};

enum class RangeStatus : std::uint8_t { Valid = 0, OutOfRange = 1 };
struct Laser {           // LASER_START or LASER_END
  float range = 0.0f;    // m, 1 mm resolution
  RangeStatus status = RangeStatus::Valid;
  std::uint8_t counter = 0;
};

struct GnssFix {
  std::int32_t lat_e7 = 0;  // latitude, 1e-7 degree
  std::int32_t lon_e7 = 0;
};

enum class FixQuality : std::uint8_t { NoFix = 0, Single = 1, Dgps = 2, RtkFixed = 4, RtkFloat = 5 };
struct GnssStatus {
  FixQuality quality = FixQuality::NoFix;
  std::uint8_t satellites = 0;
  float hdop = 0.0f;
  float height = 0.0f;  // m
  std::uint8_t counter = 0;
};

struct CameraFrame {
  std::uint16_t frame_counter = 0;
  std::uint8_t count = 0;           // CAMERA_DETECTION frames that follow
  std::uint64_t exposure_us = 0;    // time of validity, µs modulo 2^40
};

struct CameraDetection {
  std::uint8_t frame_counter = 0;   // low 4 bits of CameraFrame::frame_counter
  std::uint8_t index = 0;
  float u_left = 0.0f, v_left = 0.0f, u_right = 0.0f, v_right = 0.0f;  // px, 0.25 px resolution
  float radius = 0.0f;              // px, 0.5 px resolution
  float confidence = 0.0f;          // [0, 1] in 15 steps
};

struct PoseEst {
  float x = 0.0f, y = 0.0f;  // m east / north of the clearing point
  float heading = 0.0f;      // rad, counter-clockwise from east, in [−π, π)
  float speed = 0.0f;        // m/s
};

enum class State : std::uint8_t { Boot, Idle, Scan, Plan, Collect, Return, Serve, Standby, Fault };
struct FwState {
  State state = State::Boot;
  std::uint8_t heartbeat = 0;
  std::uint8_t balls_stored = 0;
  std::uint8_t trip = 0;
  std::uint8_t balls_remaining = 0;
  std::uint8_t flags = 0;
};

struct LoopTiming {
  std::uint16_t last_us = 0, max_us = 0, overruns = 0, cycles = 0;
};

Frame pack(const BenchControl& m);
Frame pack(const WheelCmd& m);
Frame pack(const MechCmd& m);
Frame pack(const Encoders& m);
Frame packAccel(const ImuVector& m);
Frame packGyro(const ImuVector& m);
Frame pack(const ImuHeading& m);
Frame pack(std::uint32_t laser_id, const Laser& m);
Frame pack(const GnssFix& m);
Frame pack(const GnssStatus& m);
Frame pack(const CameraFrame& m);
Frame pack(const CameraDetection& m);
Frame pack(const PoseEst& m);
Frame pack(const FwState& m);
Frame pack(const LoopTiming& m);

bool parse(const Frame& f, BenchControl& m);
bool parse(const Frame& f, WheelCmd& m);
bool parse(const Frame& f, MechCmd& m);
bool parse(const Frame& f, Encoders& m);
bool parseAccel(const Frame& f, ImuVector& m);
bool parseGyro(const Frame& f, ImuVector& m);
bool parse(const Frame& f, ImuHeading& m);
bool parse(const Frame& f, std::uint32_t laser_id, Laser& m);
bool parse(const Frame& f, GnssFix& m);
bool parse(const Frame& f, GnssStatus& m);
bool parse(const Frame& f, CameraFrame& m);
bool parse(const Frame& f, CameraDetection& m);
bool parse(const Frame& f, PoseEst& m);
bool parse(const Frame& f, FwState& m);
bool parse(const Frame& f, LoopTiming& m);

}  // namespace fw::msg
