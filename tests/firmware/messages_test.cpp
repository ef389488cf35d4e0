// The firmware's message code (generated from robot.dbc into firmware/core/robot_messages.*,
// with lockstep.cpp's SYNC and STEP_DONE on top) against the bench's DBC codec, message by
// message over robot.dbc: each side decodes what the other encodes.
#include "firmware/core/messages.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "common/random.hpp"
#include "firmware/core/lockstep.hpp"
#include "firmware/targets/link/link_hal.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/generated_code_check.hpp"
#include "firmware_iface/robot_dbc.hpp"
#include "firmware_iface/signal_codec.hpp"

namespace {

using namespace fw::msg;
using hil::fwif::CanFrame;
using hil::fwif::Message;
using hil::fwif::Signal;
using hil::fwif::SignalCodec;
using hil::fwif::testing::GeneratedCodec;
using hil::fwif::testing::Values;

const hil::fwif::Dbc& dbc() {
  static const hil::fwif::Dbc d = hil::fwif::parseDbc(hil::fwif::robotDbcText(), "robot.dbc");
  return d;
}

template <typename T>
GeneratedCodec firmwareCodec(const Message& m) {
  return hil::fwif::testing::generatedCodec<T>(
      m, [](auto& t, auto&& visit) { T::forEachSignal(t, visit); },
      [](const T& t) { return hil::fwlink::fromFirmware(pack(t)); },
      [](const CanFrame& f, T& t) { return parse(hil::fwlink::toFirmware(f), t); });
}

template <typename T>
void addCodec(std::map<std::string, GeneratedCodec>& out) {
  const Message* m = dbc().find(T::kId, T::kExtended);
  if (m == nullptr) ADD_FAILURE() << "generated struct with id " << T::kId << " is not in robot.dbc";
  else out.emplace(m->name, firmwareCodec<T>(*m));
}

// The firmware's code for every message of fw::msg::Messages, by DBC name.
template <typename... T>
std::map<std::string, GeneratedCodec> codecsOf(MessageList<T...>) {
  std::map<std::string, GeneratedCodec> out;
  (addCodec<T>(out), ...);
  return out;
}

const std::map<std::string, GeneratedCodec>& codecs() {
  static const std::map<std::string, GeneratedCodec> c = codecsOf(Messages{});
  return c;
}

// The message's code with its signal list checked, or nullptr after a failure.
const GeneratedCodec* checkedCodec(const Message& msg) {
  const auto it = codecs().find(msg.name);
  if (it == codecs().end()) {
    ADD_FAILURE() << msg.name << " is in robot.dbc but has no firmware pack/parse counterpart";
    return nullptr;
  }
  std::vector<std::string> names;
  for (const Signal& s : msg.signals) names.push_back(s.name);
  EXPECT_EQ(names, it->second.signals) << msg.name << ": the firmware's layout is for other signals";
  return names == it->second.signals ? &it->second : nullptr;
}

TEST(FirmwareMessages, EveryDbcMessageHasAFirmwareCounterpartWithItsSignals) {
  ASSERT_EQ(dbc().messages.size(), 22u);
  for (const Message& msg : dbc().messages) EXPECT_NE(checkedCodec(msg), nullptr) << msg.name;
  EXPECT_EQ(codecs().size(), dbc().messages.size());
}

TEST(FirmwareMessages, FirmwarePackedFramesDecodeWithTheBenchCodecToTheValuesPutIn) {
  hil::Rng rng(20240611);
  for (const Message& msg : dbc().messages)
    if (const GeneratedCodec* c = checkedCodec(msg)) hil::fwif::testing::expectPackedFramesDecodeToTheValuesPutIn(*c, rng);
}

TEST(FirmwareMessages, BenchEncodedFramesParseInTheFirmwareToTheValuesPutIn) {
  hil::Rng rng(77);
  for (const Message& msg : dbc().messages)
    if (const GeneratedCodec* c = checkedCodec(msg)) hil::fwif::testing::expectBenchFramesParseToTheValuesPutIn(*c, rng);
}

TEST(FirmwareMessages, ParsingAndPackingAFrameGivesItsBytesBack) {
  hil::Rng rng(5);
  for (const Message& msg : dbc().messages)
    if (const GeneratedCodec* c = checkedCodec(msg)) hil::fwif::testing::expectRepackingKeepsTheBytes(*c, rng);
}

TEST(FirmwareMessages, ParseRejectsWrongLengthsExtendedIdsAndOtherIds) {
  for (const Message& msg : dbc().messages) {
    const GeneratedCodec* c = checkedCodec(msg);
    if (c == nullptr) continue;
    CanFrame good;
    SignalCodec(msg).encode(Values(msg.signals.size(), 0.0), good);
    Values out;
    ASSERT_TRUE(c->parse(good, out)) << msg.name;
    std::vector<CanFrame> bad(4, good);
    bad[0].len = static_cast<std::uint8_t>(good.len - 1);
    bad[1].len = static_cast<std::uint8_t>(good.len + 1);  // 9 for the 8-byte ones: not a classic frame either
    bad[2].extended = true;
    bad[3].id = good.id + 1;  // often the next message, sometimes with the same length
    for (std::size_t i = 0; i < bad.size(); ++i) EXPECT_FALSE(c->parse(bad[i], out)) << msg.name << " case " << i;
  }
}

// For each scaled signal: beyond the range it saturates at the field's limit; NaN lands inside
// the field's range and leaves the other signals alone.
TEST(FirmwareMessages, PackingSaturatesAtTheFieldLimitAndSurvivesNan) {
  const Message& wheel = *dbc().find("WHEEL_CMD");
  const SignalCodec wc(wheel);
  const CanFrame w = hil::fwlink::fromFirmware(pack(WheelCmd{.left_target_rpm = 5000.0f, .right_target_rpm = -5000.0f, .counter = 9}));
  EXPECT_NEAR(wc.physical(w, 0), 3276.7, 1e-9);
  EXPECT_NEAR(wc.physical(w, 1), -3276.8, 1e-9);
  EXPECT_EQ(wc.physical(w, 2), 9.0);
  int scaled = 0;
  for (const Message& msg : dbc().messages) {
    const GeneratedCodec* c = checkedCodec(msg);
    if (c == nullptr) continue;
    const SignalCodec codec(msg);
    for (std::size_t k = 0; k < msg.signals.size(); ++k) {
      const Signal& s = msg.signals[k];
      if (s.factor == 1.0 || s.length > 16) continue;  // whole-number fields and GNSS_FIX's raw e7 degrees
      ++scaled;
      const double lo = s.is_signed ? -std::ldexp(1.0, s.length - 1) * s.factor : 0.0;
      const double hi = (std::ldexp(1.0, s.is_signed ? s.length - 1 : s.length) - 1.0) * s.factor;
      Values v;
      for (const Signal& x : msg.signals) v.push_back(x.maximum);
      const std::size_t n = (k + 1) % v.size();  // a neighbour, at its maximum
      const double keep = v[n];
      for (const double x : {1e6, -1e6, std::numeric_limits<double>::infinity(), std::nan("")}) {
        v[k] = x;
        const CanFrame f = c->pack(v);
        const double got = codec.physical(f, k);
        if (std::isnan(x)) {
          EXPECT_TRUE(got >= lo - 1e-9 && got <= hi + 1e-9) << msg.name << "." << s.name << " NaN → " << got;
        } else {
          EXPECT_NEAR(got, x > 0 ? hi : lo, 1e-9 * std::fabs(hi)) << msg.name << "." << s.name << " " << x;
        }
        EXPECT_NEAR(codec.physical(f, n), keep, hil::fwif::testing::tolerance(msg.signals[n], keep))
            << msg.name << "." << s.name << " " << x << " disturbed " << msg.signals[n].name;
      }
    }
  }
  EXPECT_EQ(scaled, 26);
}

TEST(FirmwareMessages, StepDoneWrapsTheTimeAndSaturatesALongWakeupBelowNoWakeup) {
  const Message& msg = *dbc().find("STEP_DONE");
  const SignalCodec codec(msg);
  const CanFrame f = hil::fwlink::fromFirmware(fw::makeStepDone((1ULL << 40) + 5, 1ULL << 30));
  EXPECT_EQ(codec.raw(f, 0), 5);
  EXPECT_EQ(codec.raw(f, 1), 0xFFFFFE);
  EXPECT_EQ(codec.raw(hil::fwlink::fromFirmware(fw::makeStepDoneWaitingForInput(7)), 1), 0xFFFFFF);
  std::uint64_t t = 0;
  EXPECT_TRUE(fw::parseSync(pack(Sync{.time_us = 123}), t));
  EXPECT_EQ(t, 123u);
}

// codegen.hpp's type rules, as the firmware sees them.
TEST(FirmwareMessages, FieldsAreTypedByTheirSignals) {
  static_assert(std::is_same_v<decltype(WheelCmd::left_target_rpm), float>);       // scaled, 16 bits
  static_assert(std::is_same_v<decltype(WheelCmd::counter), std::uint8_t>);        // factor 1, 8 bits
  static_assert(std::is_same_v<decltype(Encoders::left_count), std::int32_t>);     // signed 32 bits
  static_assert(std::is_same_v<decltype(MechCmd::brush), bool>);                   // 1 bit
  static_assert(std::is_same_v<decltype(FwState::state), FwState::State>);         // a value table
  static_assert(std::is_same_v<std::underlying_type_t<State>, std::uint8_t>);
  static_assert(std::is_same_v<decltype(GnssFix::latitude_raw), std::int32_t>);    // scaled, 32 bits: raw
  static_assert(std::is_same_v<decltype(CameraFrame::exposure_time_us), std::uint64_t>);  // 40 bits
  EXPECT_EQ(static_cast<int>(State::Standby), 7);
  EXPECT_EQ(WheelCmd::kId, 0x080u);
  EXPECT_EQ(WheelCmd::kLength, 5);
  EXPECT_EQ(WheelCmd::kCycleTimeMs, 5u);
  EXPECT_EQ(CameraFrame::kCountMax, 16);
  EXPECT_FLOAT_EQ(GnssFix::kLatitudeFactor, 1e-7f);
}

}  // namespace
