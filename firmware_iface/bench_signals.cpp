#include "firmware_iface/bench_signals.hpp"

namespace hil::fwif {
namespace {

constexpr BenchSignal kSync[] = {{"sync.time_us", "us", "TimeUs"}};
constexpr BenchSignal kControl[] = {{"control.command", "", "Command"}, {"control.mode", "", "Mode"}};
constexpr BenchSignal kEncoders[] = {{"encoders.left_counts", "counts", "LeftCount"},
                                     {"encoders.right_counts", "counts", "RightCount"}};
constexpr BenchSignal kImuAccel[] = {{"imu_accel.x", "m/s2", "AccelX"}, {"imu_accel.y", "m/s2", "AccelY"},
                                     {"imu_accel.z", "m/s2", "AccelZ"}, {"imu_accel.counter", "", "Counter"}};
constexpr BenchSignal kImuGyro[] = {{"imu_gyro.x", "rad/s", "GyroX"}, {"imu_gyro.y", "rad/s", "GyroY"},
                                    {"imu_gyro.z", "rad/s", "GyroZ"}, {"imu_gyro.counter", "", "Counter"}};
constexpr BenchSignal kImuHeading[] = {{"imu_heading.heading", "rad", "Heading"}, {"imu_heading.counter", "", "Counter"}};
constexpr BenchSignal kLaserStart[] = {{"laser_start.range", "m", "Range"}, {"laser_start.status", "", "Status"},
                                       {"laser_start.counter", "", "Counter"}};
constexpr BenchSignal kLaserEnd[] = {{"laser_end.range", "m", "Range"}, {"laser_end.status", "", "Status"},
                                     {"laser_end.counter", "", "Counter"}};
constexpr BenchSignal kGnssFix[] = {{"gnss_fix.latitude", "deg", "Latitude"}, {"gnss_fix.longitude", "deg", "Longitude"}};
constexpr BenchSignal kGnssStatus[] = {{"gnss_status.quality", "", "Quality"}, {"gnss_status.satellites", "", "Satellites"},
                                       {"gnss_status.hdop", "", "Hdop"}, {"gnss_status.height", "m", "Height"},
                                       {"gnss_status.counter", "", "Counter"}};
constexpr BenchSignal kCameraFrame[] = {{"camera_frame.frame_counter", "", "FrameCounter"}, {"camera_frame.count", "", "Count"},
                                        {"camera_frame.exposure_us", "us", "ExposureTimeUs"}};
constexpr BenchSignal kDetection[] = {
    {"detection.frame_counter", "", "FrameCounter"}, {"detection.index", "", "Index"},
    {"detection.u_left", "px", "ULeft"},             {"detection.v_left", "px", "VLeft"},
    {"detection.u_right", "px", "URight"},           {"detection.v_right", "px", "VRight"},
    {"detection.radius", "px", "Radius"},            {"detection.confidence", "", "Confidence"}};
constexpr BenchSignal kWheelCmd[] = {{"wheel_cmd.left_rpm", "rpm", "LeftTargetRpm"},
                                     {"wheel_cmd.right_rpm", "rpm", "RightTargetRpm"},
                                     {"wheel_cmd.counter", "", "Counter"}};
constexpr BenchSignal kMechCmd[] = {{"mech_cmd.brush", "", "Brush"}, {"mech_cmd.turntable", "", "Turntable"},
                                    {"mech_cmd.feed", "", "Feed"}, {"mech_cmd.serve_wheel", "", "ServeWheel"},
                                    {"mech_cmd.counter", "", "Counter"}};
constexpr BenchSignal kStepDone[] = {{"step_done.time_us", "us", "TimeUs"},
                                     {"step_done.next_wakeup_us", "us", "NextWakeupUs"}};
constexpr BenchSignal kFwState[] = {{"fw_state.state", "", "State"},         {"fw_state.heartbeat", "", "Heartbeat"},
                                    {"fw_state.balls_stored", "", "BallsStored"}, {"fw_state.trip", "", "Trip"},
                                    {"fw_state.balls_remaining", "", "BallsRemaining"},
                                    {"fw_state.flags", "", "Flags"}};
constexpr BenchSignal kPose[] = {{"pose.x", "m", "X"}, {"pose.y", "m", "Y"}, {"pose.heading", "rad", "Heading"},
                                 {"pose.speed", "m/s", "Speed"}};
constexpr BenchSignal kLoop[] = {{"loop.last_us", "us", "LastLoopUs"}, {"loop.max_us", "us", "MaxLoopUs"},
                                 {"loop.overruns", "", "Overruns"}, {"loop.cycles", "", "CycleCount"}};

constexpr GroupInfo kGroups[kGroupCount] = {
    {Group::Sync, "sync", Direction::ToFirmware, "SYNC", kSync},
    {Group::BenchControl, "control", Direction::ToFirmware, "BENCH_CONTROL", kControl},
    {Group::Encoders, "encoders", Direction::ToFirmware, "ENCODERS", kEncoders},
    {Group::ImuAccel, "imu_accel", Direction::ToFirmware, "IMU_ACCEL", kImuAccel},
    {Group::ImuGyro, "imu_gyro", Direction::ToFirmware, "IMU_GYRO", kImuGyro},
    {Group::ImuHeading, "imu_heading", Direction::ToFirmware, "IMU_HEADING", kImuHeading},
    {Group::LaserStart, "laser_start", Direction::ToFirmware, "LASER_START", kLaserStart},
    {Group::LaserEnd, "laser_end", Direction::ToFirmware, "LASER_END", kLaserEnd},
    {Group::GnssFix, "gnss_fix", Direction::ToFirmware, "GNSS_FIX", kGnssFix},
    {Group::GnssStatus, "gnss_status", Direction::ToFirmware, "GNSS_STATUS", kGnssStatus},
    {Group::CameraFrame, "camera_frame", Direction::ToFirmware, "CAMERA_FRAME", kCameraFrame},
    {Group::CameraDetection, "detection", Direction::ToFirmware, "CAMERA_DETECTION", kDetection},
    {Group::WheelCmd, "wheel_cmd", Direction::FromFirmware, "WHEEL_CMD", kWheelCmd},
    {Group::MechCmd, "mech_cmd", Direction::FromFirmware, "MECH_CMD", kMechCmd},
    {Group::StepDone, "step_done", Direction::FromFirmware, "STEP_DONE", kStepDone},
    {Group::FwState, "fw_state", Direction::FromFirmware, "FW_STATE", kFwState},
    {Group::PoseEst, "pose", Direction::FromFirmware, "POSE_EST", kPose},
    {Group::LoopTiming, "loop", Direction::FromFirmware, "LOOP_TIMING", kLoop},
};

}  // namespace

std::span<const GroupInfo> groups() { return kGroups; }

const GroupInfo& info(Group g) { return kGroups[static_cast<std::size_t>(g)]; }

std::optional<Group> groupNamed(std::string_view name) {
  for (const GroupInfo& g : kGroups)
    if (g.name == name) return g.group;
  return std::nullopt;
}

}  // namespace hil::fwif
