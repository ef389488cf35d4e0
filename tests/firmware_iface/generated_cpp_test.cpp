// The C++ code `hil_dbc generate --lang cpp` writes for a user's DBC (user_ecu.dbc: Motorola,
// signed, odd widths, floats, an extended id, multiplexing, a keyword as a signal name)
// against the bench's codec: every message both ways, byte for byte, and the type rules.
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "common/random.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/generated_code_check.hpp"
#include "user_ecu_messages.hpp"

namespace hil::fwif {
namespace {

using testing::GeneratedCodec;

const Dbc& userDbc() {
  static const Dbc d = loadDbc(std::string(HIL_SOURCE_DIR) + "/tests/firmware_iface/user_ecu.dbc");
  return d;
}

CanFrame toCan(const fw::Frame& f) {
  CanFrame c{.id = f.id, .extended = f.extended, .len = f.len};
  std::memcpy(c.data.data(), f.data, sizeof f.data);
  return c;
}

fw::Frame toFw(const CanFrame& c) {
  fw::Frame f{.id = c.id, .extended = c.extended, .len = c.len};
  std::memcpy(f.data, c.data.data(), sizeof f.data);
  return f;
}

template <typename T>
void add(std::map<std::string, GeneratedCodec>& out) {
  const Message* m = userDbc().find(T::kId, T::kExtended);
  if (m == nullptr) {
    ADD_FAILURE() << "generated struct with id " << T::kId << " is not in user_ecu.dbc";
    return;
  }
  out.emplace(m->name, testing::generatedCodec<T>(
                           *m, [](auto& t, auto&& visit) { T::forEachSignal(t, visit); },
                           [](const T& t) { return toCan(user_ecu::pack(t)); },
                           [](const CanFrame& f, T& t) { return user_ecu::parse(toFw(f), t); }));
}

template <typename... T>
std::map<std::string, GeneratedCodec> codecsOf(user_ecu::MessageList<T...>) {
  std::map<std::string, GeneratedCodec> out;
  (add<T>(out), ...);
  return out;
}

const std::map<std::string, GeneratedCodec>& codecs() {
  static const std::map<std::string, GeneratedCodec> c = codecsOf(user_ecu::Messages{});
  return c;
}

TEST(GeneratedCpp, HasAStructWithTheSignalsOfEveryMessageOfAUserDbc) {
  ASSERT_EQ(codecs().size(), userDbc().messages.size());
  for (const Message& m : userDbc().messages) {
    std::vector<std::string> names;
    for (const Signal& s : m.signals) names.push_back(s.name);
    ASSERT_EQ(codecs().count(m.name), 1u) << m.name;
    EXPECT_EQ(codecs().at(m.name).signals, names) << m.name;
  }
}

TEST(GeneratedCpp, UserDbcFramesPackAndParseLikeTheBenchCodec) {
  Rng rng(21);
  for (const auto& [name, codec] : codecs()) {
    testing::expectPackedFramesDecodeToTheValuesPutIn(codec, rng);
    testing::expectBenchFramesParseToTheValuesPutIn(codec, rng);
    testing::expectRepackingKeepsTheBytes(codec, rng);
  }
}

TEST(GeneratedCpp, AMultiplexedMessageCarriesOnlyWhatItsMultiplexorSelects) {
  user_ecu::Diag d;
  d.page = 1;
  d.voltage = 12.5f;   // page 0 only
  d.odometer_raw = 123456789;
  const fw::Frame f = user_ecu::pack(d);
  user_ecu::Diag back;
  ASSERT_TRUE(user_ecu::parse(f, back));
  EXPECT_EQ(back.odometer_raw, 123456789u);
  EXPECT_EQ(back.voltage, 0.0f);  // not in the frame: left as it was
}

TEST(GeneratedCpp, ParseRejectsAFrameOfAnotherKind) {
  user_ecu::ImuRaw imu;
  imu.yaw_rate = -12.25f;
  fw::Frame f = user_ecu::pack(imu);
  EXPECT_TRUE(f.extended);
  user_ecu::ImuRaw back;
  ASSERT_TRUE(user_ecu::parse(f, back));
  EXPECT_EQ(back.yaw_rate, -12.25f);  // IEEE float: exact
  f.extended = false;
  EXPECT_FALSE(user_ecu::parse(f, back));
}

TEST(GeneratedCpp, FieldsAreTypedAndNamedByTheRules) {
  static_assert(std::is_same_v<decltype(user_ecu::MotorStatus::speed), float>);            // Motorola, scaled
  static_assert(std::is_same_v<decltype(user_ecu::MotorStatus::mode), user_ecu::MotorStatus::Mode>);
  static_assert(std::is_same_v<decltype(user_ecu::MotorStatus::enabled), bool>);
  static_assert(std::is_same_v<decltype(user_ecu::MotorStatus::current), std::int16_t>);   // 14 bits signed
  static_assert(std::is_same_v<decltype(user_ecu::ImuRaw::pitch), float>);                 // IEEE float
  static_assert(std::is_same_v<decltype(user_ecu::Diag::odometer_raw), std::uint32_t>);    // 32 bits scaled
  static_assert(std::is_same_v<decltype(user_ecu::Small::default_), std::uint8_t>);        // a keyword
  static_assert(std::is_same_v<decltype(user_ecu::Small::level), float>);
  EXPECT_EQ(static_cast<int>(user_ecu::Diag::Status::V3DFix), 1);
  EXPECT_EQ(static_cast<int>(user_ecu::Diag::Status::Reserved3), 3);
  EXPECT_EQ(user_ecu::ImuRaw::kCycleTimeMs, 20u);
  EXPECT_EQ(user_ecu::Small::kDefaultMax, 100);
  EXPECT_FLOAT_EQ(user_ecu::MotorStatus::kTemperatureOffset, -40.0f);
}

}  // namespace
}  // namespace hil::fwif
