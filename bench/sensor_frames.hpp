#pragma once
// Sensor samples → the frames that carry them, through the firmware's catalogue (its DBC and
// signal map), at the single place frames are produced for the firmware. A camera frame becomes
// CAMERA_FRAME followed by one CAMERA_DETECTION per detection (at most the 16 the message's
// index can number); a GNSS fix becomes GNSS_STATUS then GNSS_FIX (so the quality is known when
// the fix arrives); an IMU sample its accelerometer, gyroscope and heading frames. Groups the
// catalogue does not bind are left out.

#include <vector>

#include "firmware_iface/can_frame.hpp"
#include "firmware_iface/catalogue.hpp"
#include "plant/sensors/sensor_suite.hpp"

namespace hil::bench {

inline constexpr std::size_t kMaxDetectionFrames = 16;

// Appends the frames for `sample` to `out`.
void appendFrames(const sensors::SensorSample& sample, const fwif::Catalogue& catalogue, std::vector<fwif::CanFrame>& out);

}  // namespace hil::bench
