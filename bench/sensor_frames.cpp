#include "bench/sensor_frames.hpp"

#include <algorithm>
#include <cmath>

namespace hil::bench {
namespace {

using fwif::Group;
using fwif::GroupValues;

constexpr std::uint64_t kTime40 = (1ULL << 40) - 1;

double counter(std::uint32_t seq, std::uint32_t modulo) { return static_cast<double>(seq % modulo); }

struct Emitter {
  const fwif::Catalogue& catalogue;
  std::vector<fwif::CanFrame>& out;
  void operator()(Group g, const GroupValues& v) const {
    fwif::CanFrame f;
    if (catalogue.encode(g, v, f)) out.push_back(f);
  }
};

void emit(const sensors::EncoderSample& s, const Emitter& e) {
  e(Group::Encoders, {static_cast<double>(s.left), static_cast<double>(s.right)});
}

void emit(const sensors::ImuSample& s, const Emitter& e) {
  const double c = counter(s.stamp.seq, 65536);
  e(Group::ImuAccel, {s.accel.x(), s.accel.y(), s.accel.z(), c});
  e(Group::ImuGyro, {s.gyro.x(), s.gyro.y(), s.gyro.z(), c});
  e(Group::ImuHeading, {s.heading, c});
}

void emit(const sensors::LaserSample& s, const Emitter& e) {
  const Group g = s.which == sensors::TrackLaser::Start ? Group::LaserStart : Group::LaserEnd;
  e(g, {s.range, s.status == sensors::RangeStatus::Valid ? 0.0 : 1.0, counter(s.stamp.seq, 256)});
}

void emit(const sensors::GnssFix& s, const Emitter& e) {
  e(Group::GnssStatus, {static_cast<double>(s.quality), static_cast<double>(s.satellites), s.hdop, s.position.height,
                        counter(s.stamp.seq, 256)});
  e(Group::GnssFix, {s.position.lat_deg, s.position.lon_deg});
}

void emit(const sensors::CameraFrame& s, const Emitter& e) {
  const std::size_t n = std::min(s.detections.size(), kMaxDetectionFrames);
  const auto exposure = static_cast<std::uint64_t>(s.stamp.valid.count()) & kTime40;
  e(Group::CameraFrame, {counter(s.stamp.seq, 65536), static_cast<double>(n), static_cast<double>(exposure)});
  for (std::size_t i = 0; i < n; ++i) {
    const sensors::CameraDetection& d = s.detections[i];
    e(Group::CameraDetection, {counter(s.stamp.seq, 16), static_cast<double>(i), d.u_left, d.v_left, d.u_right,
                               d.v_right, d.radius_px, d.confidence});
  }
}

}  // namespace

void appendFrames(const sensors::SensorSample& sample, const fwif::Catalogue& catalogue, std::vector<fwif::CanFrame>& out) {
  const Emitter e{catalogue, out};
  std::visit([&](const auto& s) { emit(s, e); }, sample);
}

}  // namespace hil::bench
