// The firmware's hand-written packing (firmware/core/messages.cpp, lockstep.cpp) against the
// bench's DBC codec, message by message over robot.dbc: each side decodes what the other encodes.
#include "firmware/core/messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/random.hpp"
#include "firmware/core/lockstep.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/signal_codec.hpp"

namespace {

using namespace fw::msg;
using hil::fwif::CanFrame;
using hil::fwif::Message;
using hil::fwif::Signal;
using hil::fwif::SignalCodec;
using Values = std::vector<double>;  // physical values, one per DBC signal in the DBC's order

// A DBC message's firmware counterpart: the signals it carries, in order, and its functions
// (empty where the firmware never sends, or never reads, the message).
struct Binding {
  std::vector<std::string> signals;
  std::function<fw::Frame(const Values&)> pack;
  std::function<bool(const fw::Frame&, Values&)> parse;
};

// One struct member carrying one DBC signal, `per_unit` member units per physical unit.
template <typename T>
struct Field {
  std::string signal;
  std::function<void(T&, double)> set;
  std::function<double(const T&)> get;
};
template <typename T, typename M>
Field<T> fld(std::string signal, M T::*member, double per_unit = 1.0) {
  return {std::move(signal),
          [=](T& t, double v) {
            if constexpr (std::is_floating_point_v<M>) t.*member = static_cast<M>(v * per_unit);
            else if constexpr (std::is_same_v<M, bool>) t.*member = v != 0.0;
            else t.*member = static_cast<M>(std::llround(v * per_unit));
          },
          [=](const T& t) { return static_cast<double>(t.*member) / per_unit; }};
}

// Fills a T from the values and packs it; parses into a T and reads the values back.
template <typename T>
Binding bind(std::vector<Field<T>> fields,
             std::function<fw::Frame(const T&)> packer = [](const T& t) { return pack(t); },
             std::function<bool(const fw::Frame&, T&)> parser = [](const fw::Frame& f, T& t) { return parse(f, t); }) {
  Binding b;
  for (const Field<T>& x : fields) b.signals.push_back(x.signal);
  if (packer)
    b.pack = [=](const Values& v) {
      T t{};
      for (std::size_t i = 0; i < fields.size(); ++i) fields[i].set(t, v.at(i));
      return packer(t);
    };
  if (parser)
    b.parse = [=](const fw::Frame& f, Values& v) {
      T t{};
      if (!parser(f, t)) return false;
      v.clear();
      for (const Field<T>& x : fields) v.push_back(x.get(t));
      return true;
    };
  return b;
}

// SYNC and STEP_DONE have no struct in the firmware; these stand in for one.
struct Sync { std::uint64_t time_us = 0; };
struct StepDone { std::uint64_t time_us = 0, wakeup_us = 0; };
fw::Frame packStepDone(const StepDone& s) {
  if (s.wakeup_us == fw::kNoWakeup) return fw::makeStepDoneWaitingForInput(s.time_us);
  return fw::makeStepDone(s.time_us, s.wakeup_us);
}
template <std::uint32_t kId>
Binding laser() {
  return bind<Laser>({fld("Range", &Laser::range), fld("Status", &Laser::status), fld("Counter", &Laser::counter)},
                     [](const Laser& l) { return pack(kId, l); },
                     [](const fw::Frame& f, Laser& l) { return parse(f, kId, l); });
}
Binding imu(const std::string& a, fw::Frame (*packer)(const ImuVector&),
            bool (*parser)(const fw::Frame&, ImuVector&)) {
  return bind<ImuVector>({fld(a + "X", &ImuVector::x), fld(a + "Y", &ImuVector::y), fld(a + "Z", &ImuVector::z),
                          fld("Counter", &ImuVector::counter)},
                         packer, parser);
}

// Every robot.dbc message the firmware handles, by DBC name.
const std::map<std::string, Binding>& bindings() {
  using CD = CameraDetection;
  static const std::map<std::string, Binding> table = {
      {"SYNC", bind<Sync>({fld("TimeUs", &Sync::time_us)}, nullptr,
                          [](const fw::Frame& f, Sync& s) { return fw::parseSync(f, s.time_us); })},
      {"STEP_DONE",
       bind<StepDone>({fld("TimeUs", &StepDone::time_us), fld("NextWakeupUs", &StepDone::wakeup_us)}, packStepDone,
                      nullptr)},
      {"BENCH_CONTROL", bind<BenchControl>({fld("Command", &BenchControl::command), fld("Mode", &BenchControl::mode)})},
      {"WHEEL_CMD", bind<WheelCmd>({fld("LeftTargetRpm", &WheelCmd::left_rpm),
                                    fld("RightTargetRpm", &WheelCmd::right_rpm), fld("Counter", &WheelCmd::counter)})},
      {"MECH_CMD", bind<MechCmd>({fld("Brush", &MechCmd::brush), fld("Turntable", &MechCmd::turntable),
                                  fld("Feed", &MechCmd::feed), fld("ServeWheel", &MechCmd::serve_wheel),
                                  fld("Counter", &MechCmd::counter)})},
      {"ENCODERS", bind<Encoders>({fld("LeftCount", &Encoders::left), fld("RightCount", &Encoders::right)})},
      {"IMU_ACCEL", imu("Accel", packAccel, parseAccel)},
      {"IMU_GYRO", imu("Gyro", packGyro, parseGyro)},
      {"IMU_HEADING", bind<ImuHeading>({fld("Heading", &ImuHeading::heading), fld("Counter", &ImuHeading::counter)})},
      {"LASER_START", laser<kLaserStartId>()},
      {"LASER_END", laser<kLaserEndId>()},
      {"GNSS_FIX", bind<GnssFix>({fld("Latitude", &GnssFix::lat_e7, 1e7), fld("Longitude", &GnssFix::lon_e7, 1e7)})},
      {"GNSS_STATUS", bind<GnssStatus>({fld("Quality", &GnssStatus::quality),
                                        fld("Satellites", &GnssStatus::satellites), fld("Hdop", &GnssStatus::hdop),
                                        fld("Height", &GnssStatus::height), fld("Counter", &GnssStatus::counter)})},
      {"CAMERA_FRAME", bind<CameraFrame>({fld("FrameCounter", &CameraFrame::frame_counter),
                                          fld("Count", &CameraFrame::count),
                                          fld("ExposureTimeUs", &CameraFrame::exposure_us)})},
      {"CAMERA_DETECTION", bind<CD>({fld("FrameCounter", &CD::frame_counter), fld("Index", &CD::index),
                                     fld("ULeft", &CD::u_left), fld("VLeft", &CD::v_left), fld("URight", &CD::u_right),
                                     fld("VRight", &CD::v_right), fld("Radius", &CD::radius),
                                     fld("Confidence", &CD::confidence)})},
      {"POSE_EST", bind<PoseEst>({fld("X", &PoseEst::x), fld("Y", &PoseEst::y), fld("Heading", &PoseEst::heading),
                                  fld("Speed", &PoseEst::speed)})},
      {"FW_STATE", bind<FwState>({fld("State", &FwState::state), fld("Heartbeat", &FwState::heartbeat),
                                  fld("BallsStored", &FwState::balls_stored), fld("Trip", &FwState::trip),
                                  fld("BallsRemaining", &FwState::balls_remaining), fld("Flags", &FwState::flags)})},
      {"LOOP_TIMING", bind<LoopTiming>({fld("LastLoopUs", &LoopTiming::last_us),
                                        fld("MaxLoopUs", &LoopTiming::max_us), fld("Overruns", &LoopTiming::overruns),
                                        fld("CycleCount", &LoopTiming::cycles)})},
  };
  return table;
}

const hil::fwif::Dbc& dbc() {
  static const hil::fwif::Dbc d = hil::fwif::parseDbc(hil::fwif::robotDbcText(), "robot.dbc");
  return d;
}

CanFrame toBench(const fw::Frame& f) {
  CanFrame c{.id = f.id, .extended = f.extended, .len = f.len};
  std::copy(std::begin(f.data), std::end(f.data), c.data.begin());
  return c;
}
fw::Frame toFirmware(const CanFrame& c) {
  fw::Frame f{.id = c.id, .extended = c.extended, .len = c.len};
  std::copy(c.data.begin(), c.data.begin() + 8, std::begin(f.data));
  return f;
}

// Trial 0 puts every signal at its minimum, 1 at its maximum, later ones at random in range
// (whole numbers where the factor is 1, off the resolution grid otherwise).
Values trialValues(const Message& msg, int trial, hil::Rng& rng) {
  Values v;
  for (const Signal& s : msg.signals) {
    double x = trial == 0 ? s.minimum : trial == 1 ? s.maximum : rng.uniform(s.minimum, s.maximum);
    if (s.factor == 1.0) x = std::round(x);
    v.push_back(x);
  }
  return v;
}

// Half a resolution step for the rounding, plus single-precision slack.
double tolerance(const Signal& s, double v) {
  return s.factor == 1.0 ? 0.0 : 0.5 * s.factor + 1e-6 * std::fabs(v) + 1e-9;
}

// The message's binding with its signal list checked, or nullptr after a failure.
const Binding* bindingOf(const Message& msg) {
  const auto it = bindings().find(msg.name);
  if (it == bindings().end()) {
    ADD_FAILURE() << msg.name << " is in robot.dbc but has no firmware pack/parse counterpart";
    return nullptr;
  }
  std::vector<std::string> names;
  for (const Signal& s : msg.signals) names.push_back(s.name);
  EXPECT_EQ(names, it->second.signals) << msg.name << ": the firmware's layout is for other signals";
  return names == it->second.signals ? &it->second : nullptr;
}

TEST(FirmwareMessages, EveryDbcMessageHasAFirmwareCounterpartInItsDirection) {
  ASSERT_EQ(dbc().messages.size(), 18u);
  for (const Message& msg : dbc().messages) {
    const Binding* b = bindingOf(msg);
    if (b == nullptr) continue;
    EXPECT_TRUE(msg.sender != "Firmware" || b->pack) << msg.name << ": the firmware sends it but cannot pack it";
    EXPECT_TRUE(msg.sender != "Bench" || b->parse) << msg.name << ": the firmware reads it but cannot parse it";
  }
  for (const auto& [name, b] : bindings()) EXPECT_NE(dbc().find(name), nullptr) << name << " is not in robot.dbc";
}

TEST(FirmwareMessages, FirmwarePackedFramesDecodeWithTheBenchCodecToTheValuesPutIn) {
  hil::Rng rng(20240611);
  int checked = 0;
  for (const Message& msg : dbc().messages) {
    const Binding* b = bindingOf(msg);
    if (b == nullptr || !b->pack) continue;
    const SignalCodec codec(msg);
    std::uint64_t used = 0;  // payload bits the DBC assigns to signals
    for (const Signal& s : msg.signals) used |= ((1ULL << s.length) - 1) << s.start_bit;  // all under 64 bits
    for (int trial = 0; trial < 300; ++trial) {
      const Values v = trialValues(msg, trial, rng);
      const CanFrame f = toBench(b->pack(v));
      ASSERT_EQ(f.id, msg.id) << msg.name;
      ASSERT_FALSE(f.extended) << msg.name;
      ASSERT_EQ(f.len, msg.dlc) << msg.name;
      std::uint64_t word = 0;
      for (std::size_t i = 0; i < 8; ++i) word |= std::uint64_t{f.data[i]} << (8 * i);
      EXPECT_EQ(word & ~used, 0u) << msg.name << ": bits outside every signal are set";
      for (std::size_t k = 0; k < msg.signals.size(); ++k)
        EXPECT_NEAR(codec.physical(f, k), v[k], tolerance(msg.signals[k], v[k]))
            << msg.name << "." << msg.signals[k].name << " trial " << trial;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 17);  // every message but SYNC
}

TEST(FirmwareMessages, BenchEncodedFramesParseInTheFirmwareToTheValuesPutIn) {
  hil::Rng rng(77);
  int checked = 0;
  for (const Message& msg : dbc().messages) {
    const Binding* b = bindingOf(msg);
    if (b == nullptr || !b->parse) continue;
    const SignalCodec codec(msg);
    for (int trial = 0; trial < 300; ++trial) {
      const Values v = trialValues(msg, trial, rng);
      CanFrame c;
      ASSERT_EQ(codec.encode(v, c), 0) << msg.name << " trial " << trial;
      Values got;
      ASSERT_TRUE(b->parse(toFirmware(c), got)) << msg.name << " trial " << trial;
      ASSERT_EQ(got.size(), v.size()) << msg.name;
      for (std::size_t k = 0; k < v.size(); ++k) {
        const double bench = codec.physical(c, k);
        const std::string what = msg.name + "." + msg.signals[k].name;
        EXPECT_NEAR(got[k], bench, 1e-6 * std::max(1.0, std::fabs(bench))) << what;
        EXPECT_NEAR(got[k], v[k], tolerance(msg.signals[k], v[k])) << what;
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked, 17);  // every message but STEP_DONE
}

TEST(FirmwareMessages, ParseRejectsWrongLengthsExtendedIdsAndOtherIds) {
  for (const Message& msg : dbc().messages) {
    const Binding* b = bindingOf(msg);
    if (b == nullptr || !b->parse) continue;
    CanFrame good;
    SignalCodec(msg).encode(Values(msg.signals.size(), 0.0), good);
    Values out;
    ASSERT_TRUE(b->parse(toFirmware(good), out)) << msg.name;
    std::vector<CanFrame> bad(4, good);
    bad[0].len = static_cast<std::uint8_t>(good.len - 1);
    bad[1].len = static_cast<std::uint8_t>(good.len + 1);  // 9 for the 8-byte ones: not a classic frame either
    bad[2].extended = true;
    bad[3].id = good.id + 1;  // often the next message, sometimes with the same length
    for (std::size_t i = 0; i < bad.size(); ++i)
      EXPECT_FALSE(b->parse(toFirmware(bad[i]), out)) << msg.name << " case " << i;
  }
}

// For each scaled signal of a message the firmware packs: beyond the range it saturates at the
// field's limit; NaN lands inside the field's range and leaves the other signals alone.
TEST(FirmwareMessages, PackingSaturatesAtTheFieldLimitAndSurvivesNan) {
  const Message& wheel = *dbc().find("WHEEL_CMD");
  const SignalCodec wc(wheel);
  const CanFrame w = toBench(pack(WheelCmd{5000.0f, -5000.0f, 9}));
  EXPECT_NEAR(wc.physical(w, 0), 3276.7, 1e-9);
  EXPECT_NEAR(wc.physical(w, 1), -3276.8, 1e-9);
  EXPECT_EQ(wc.physical(w, 2), 9.0);
  int scaled = 0;
  for (const Message& msg : dbc().messages) {
    const Binding* b = bindingOf(msg);
    if (b == nullptr || !b->pack) continue;
    const SignalCodec codec(msg);
    for (std::size_t k = 0; k < msg.signals.size(); ++k) {
      const Signal& s = msg.signals[k];
      if (s.factor == 1.0 || s.length > 16) continue;  // whole-number fields and GNSS_FIX's e7 degrees
      ++scaled;
      const double lo = s.is_signed ? -std::ldexp(1.0, s.length - 1) * s.factor : 0.0;
      const double hi = (std::ldexp(1.0, s.is_signed ? s.length - 1 : s.length) - 1.0) * s.factor;
      Values v;
      for (const Signal& x : msg.signals) v.push_back(x.maximum);
      const std::size_t n = (k + 1) % v.size();  // a neighbour, at its maximum
      const double keep = v[n];
      for (const double x : {1e6, -1e6, std::numeric_limits<double>::infinity(), std::nan("")}) {
        v[k] = x;
        const CanFrame f = toBench(b->pack(v));
        const double got = codec.physical(f, k);
        if (std::isnan(x)) {
          EXPECT_TRUE(got >= lo - 1e-9 && got <= hi + 1e-9) << msg.name << "." << s.name << " NaN → " << got;
        } else {
          EXPECT_NEAR(got, x > 0 ? hi : lo, 1e-9 * std::fabs(hi)) << msg.name << "." << s.name << " " << x;
        }
        EXPECT_NEAR(codec.physical(f, n), keep, tolerance(msg.signals[n], keep))
            << msg.name << "." << s.name << " " << x << " disturbed " << msg.signals[n].name;
      }
    }
  }
  EXPECT_EQ(scaled, 23);
}

TEST(FirmwareMessages, StepDoneWrapsTheTimeAndSaturatesALongWakeupBelowNoWakeup) {
  const Message& msg = *dbc().find("STEP_DONE");
  const SignalCodec codec(msg);
  const CanFrame f = toBench(fw::makeStepDone((1ULL << 40) + 5, 1ULL << 30));
  EXPECT_EQ(codec.raw(f, 0), 5);
  EXPECT_EQ(codec.raw(f, 1), 0xFFFFFE);
  EXPECT_EQ(codec.raw(toBench(fw::makeStepDoneWaitingForInput(7)), 1), 0xFFFFFF);
}

}  // namespace
