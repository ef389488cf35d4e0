// The C99 code `hil_dbc generate --lang c` writes, for robot.dbc and for a user's DBC
// (user_ecu.dbc: Motorola, signed, odd widths, floats, an extended id, multiplexing), against
// the bench's codec: every message both ways, and byte for byte through unpack and pack.
#include <cstdint>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "common/random.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/generated_code_check.hpp"
#include "firmware_iface/robot_dbc.hpp"
#include "robot.h"
#include "user_ecu.h"

namespace hil::fwif {
namespace {

using testing::GeneratedCodec;

const Dbc& robotDbc() {
  static const Dbc d = parseDbc(robotDbcText(), "robot.dbc");
  return d;
}

const Dbc& userDbc() {
  static const Dbc d = loadDbc(std::string(HIL_SOURCE_DIR) + "/tests/firmware_iface/user_ecu.dbc");
  return d;
}

template <typename T, typename Visit>
void add(std::map<std::string, GeneratedCodec>& out, const Dbc& dbc, std::uint32_t id, bool extended, Visit visit,
         int (*pack)(std::uint8_t*, std::size_t, const T*), int (*unpack)(T*, const std::uint8_t*, std::size_t)) {
  const Message* m = dbc.find(id, extended);
  if (m == nullptr) {
    ADD_FAILURE() << "the C code has a message with id " << id << " the DBC does not have";
    return;
  }
  out.emplace(m->name, testing::generatedCodec<T>(
                           *m, visit,
                           [m, pack](const T& t) {
                             CanFrame f{.id = m->id, .extended = m->extended, .len = static_cast<std::uint8_t>(m->dlc)};
                             EXPECT_EQ(pack(f.data.data(), f.len, &t), m->dlc) << m->name;
                             return f;
                           },
                           [unpack](const CanFrame& f, T& t) { return unpack(&t, f.data.data(), f.len) == 0; }));
}

// Every message of a generated C header, through its X-macros.
#define HIL_VISIT_FIELD(type, field, name) visit(name, m.field);
#define HIL_ADD_MESSAGE(name, NAME)                                                    \
  add(out, dbc, NAME##_FRAME_ID, NAME##_IS_EXTENDED != 0,                              \
      [](auto& m, auto&& visit) {                                                      \
        (void)m;                                                                       \
        (void)visit;                                                                   \
        NAME##_SIGNALS(HIL_VISIT_FIELD)                                                \
      },                                                                               \
      name##_pack, name##_unpack);

#define HIL_C_CODECS(MESSAGES, DBC)          \
  [] {                                       \
    std::map<std::string, GeneratedCodec> out; \
    const Dbc& dbc = DBC();                  \
    MESSAGES(HIL_ADD_MESSAGE)                \
    return out;                              \
  }()

const std::map<std::string, GeneratedCodec>& robotCodecs() {
  static const std::map<std::string, GeneratedCodec> c = HIL_C_CODECS(ROBOT_MESSAGES, robotDbc);
  return c;
}

const std::map<std::string, GeneratedCodec>& userCodecs() {
  static const std::map<std::string, GeneratedCodec> c = HIL_C_CODECS(USER_ECU_MESSAGES, userDbc);
  return c;
}

struct Case {
  const char* name;
  const Dbc& (*dbc)();
  const std::map<std::string, GeneratedCodec>& (*codecs)();
};
const Case kCases[] = {{"robot.dbc", robotDbc, robotCodecs}, {"user_ecu.dbc", userDbc, userCodecs}};

TEST(GeneratedC, HasAStructWithTheSignalsOfEveryMessage) {
  for (const Case& c : kCases) {
    ASSERT_EQ(c.codecs().size(), c.dbc().messages.size()) << c.name;
    for (const Message& m : c.dbc().messages) {
      std::vector<std::string> names;
      for (const Signal& s : m.signals) names.push_back(s.name);
      ASSERT_EQ(c.codecs().count(m.name), 1u) << c.name << ": " << m.name;
      EXPECT_EQ(c.codecs().at(m.name).signals, names) << c.name << ": " << m.name;
    }
  }
}

TEST(GeneratedC, PackedFramesDecodeWithTheBenchCodecToTheValuesPutIn) {
  Rng rng(11);
  for (const Case& c : kCases)
    for (const auto& [name, codec] : c.codecs()) testing::expectPackedFramesDecodeToTheValuesPutIn(codec, rng);
}

TEST(GeneratedC, BenchEncodedFramesUnpackToTheValuesPutIn) {
  Rng rng(12);
  for (const Case& c : kCases)
    for (const auto& [name, codec] : c.codecs()) testing::expectBenchFramesParseToTheValuesPutIn(codec, rng);
}

TEST(GeneratedC, UnpackingAndPackingAPayloadGivesItsBytesBack) {
  Rng rng(13);
  for (const Case& c : kCases)
    for (const auto& [name, codec] : c.codecs()) testing::expectRepackingKeepsTheBytes(codec, rng);
}

TEST(GeneratedC, PackAndUnpackReportABufferShorterThanTheMessage) {
  std::uint8_t buffer[8] = {};
  robot_wheel_cmd_t w{};
  EXPECT_EQ(robot_wheel_cmd_pack(buffer, 4, &w), ROBOT_ERROR_SIZE);
  EXPECT_EQ(robot_wheel_cmd_pack(buffer, sizeof buffer, &w), 5);
  EXPECT_EQ(robot_wheel_cmd_unpack(&w, buffer, 4), ROBOT_ERROR_SIZE);
  EXPECT_EQ(robot_wheel_cmd_unpack(&w, buffer, 5), ROBOT_OK);
}

TEST(GeneratedC, DefinesIdsLengthsCycleTimesScalesAndValueTables) {
  EXPECT_EQ(ROBOT_WHEEL_CMD_FRAME_ID, 0x080u);
  EXPECT_EQ(ROBOT_WHEEL_CMD_LENGTH, 5u);
  EXPECT_EQ(ROBOT_WHEEL_CMD_CYCLE_TIME_MS, 5u);
  EXPECT_EQ(ROBOT_SYNC_CYCLE_TIME_MS, 0u);
  EXPECT_FLOAT_EQ(ROBOT_WHEEL_CMD_LEFT_TARGET_RPM_FACTOR, 0.1f);
  EXPECT_EQ(ROBOT_FW_STATE_STATE_STANDBY, 7);
  EXPECT_EQ(ROBOT_GNSS_STATUS_QUALITY_RTK_FIXED, 4);
  EXPECT_EQ(USER_ECU_IMU_RAW_FRAME_ID, 0x18FF0100u);
  EXPECT_EQ(USER_ECU_IMU_RAW_IS_EXTENDED, 1);
  EXPECT_EQ(USER_ECU_DIAG_STATUS_NO_FIX, 0);
  EXPECT_EQ(USER_ECU_DIAG_STATUS_V3_D_FIX, 1);  // "3D fix": an identifier cannot start with a digit
  EXPECT_EQ(USER_ECU_DIAG_STATUS_RESERVED2, 2);  // the same description twice: the value tells them apart
  EXPECT_EQ(USER_ECU_DIAG_STATUS_RESERVED3, 3);
  EXPECT_EQ(USER_ECU_SMALL_DEFAULT_MAX, 100);
  EXPECT_FLOAT_EQ(USER_ECU_SMALL_LEVEL_OFFSET, -5.0f);
}

TEST(GeneratedC, PacksMotorolaSignalsFromTheirMostSignificantBit) {
  user_ecu_motor_status_t m{};
  m.speed = 1.0f;         // raw 100 = 0x0064 in bytes 0..1, most significant first
  m.temperature = -39.5f;  // raw 1 in 11 bits from byte 2's MSB: byte 2 = 0x00, byte 3 = 0x20
  m.enabled = true;        // byte 3 bit 1
  std::uint8_t b[8] = {};
  ASSERT_EQ(user_ecu_motor_status_pack(b, sizeof b, &m), 8);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x64);
  EXPECT_EQ(b[2], 0x00);
  EXPECT_EQ(b[3], 0x22);
}

}  // namespace
}  // namespace hil::fwif
