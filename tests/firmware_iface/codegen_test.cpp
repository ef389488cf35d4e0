// The generators' naming and type rules (firmware_iface/codegen.hpp), what they write, and what
// they refuse to write, with the file, line and signal.
#include "firmware_iface/codegen.hpp"

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/robot_dbc.hpp"

namespace hil::fwif::codegen {
namespace {

Dbc one(const std::string& signals, int dlc = 8, const std::string& extra = "") {
  return parseDbc("BU_: Ecu Tester\nBO_ 291 MOTOR: " + std::to_string(dlc) + " Ecu\n" + signals + extra, "user.dbc");
}

// The message of `one`, modelled, or the generator's error message.
std::string errorOf(const Dbc& dbc) {
  try {
    buildModel(dbc, "user.dbc");
  } catch (const DbcError& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void expectLines(const std::string& text, std::initializer_list<const char*> lines) {
  for (const char* line : lines) EXPECT_TRUE(contains(text, line)) << "missing: " << line << "\nin:\n" << text;
}

TEST(CodegenNames, SplitIntoWordsAtUnderscoresCaseChangesAndAcronyms) {
  EXPECT_EQ(camelCase("WHEEL_CMD"), "WheelCmd");
  EXPECT_EQ(camelCase("IMU_ACCEL"), "ImuAccel");
  EXPECT_EQ(camelCase("no fix (0)"), "NoFix0");
  EXPECT_EQ(snakeCase("LeftTargetRpm"), "left_target_rpm");
  EXPECT_EQ(snakeCase("ULeft"), "u_left");
  EXPECT_EQ(snakeCase("HDOPValue"), "hdop_value");
  EXPECT_EQ(snakeCase("Can2Rx"), "can2_rx");
  EXPECT_EQ(snakeCase("ExposureTimeUs"), "exposure_time_us");
  EXPECT_EQ(upperSnakeCase("RtkFixed"), "RTK_FIXED");
}

TEST(CodegenNames, KeywordsOfCAndCppGetATrailingUnderscore) {
  EXPECT_EQ(notKeyword("default"), "default_");
  EXPECT_EQ(notKeyword("restrict"), "restrict_");  // C99 only
  EXPECT_EQ(notKeyword("requires"), "requires_");  // C++20 only
  EXPECT_EQ(notKeyword("speed"), "speed");
}

TEST(CodegenTypes, FollowTheValueTableTheBitsTheFactorAndTheValueType) {
  const Dbc dbc = one(" SG_ On : 0|1@1+ (1,0) [0|1] \"\" Tester\n"
                      " SG_ Gear : 1|3@1+ (1,0) [0|7] \"\" Tester\n"
                      " SG_ Count : 4|12@1- (1,0) [0|0] \"\" Tester\n"
                      " SG_ Temp : 16|10@1+ (0.5,-40) [-40|471.5] \"degC\" Tester\n"
                      " SG_ Lat : 26|32@1- (1e-7,0) [-90|90] \"deg\" Tester\n",
                      8, "VAL_ 291 Gear 0 \"Park\" 1 \"Drive\" ;\n");
  const Model m = buildModel(dbc, "user.dbc");
  const std::vector<Field>& f = m.messages.at(0).fields;
  EXPECT_EQ(f[0].kind, FieldKind::Bool);
  EXPECT_EQ(f[1].kind, FieldKind::Enum);
  ASSERT_EQ(f[1].values.size(), 2u);
  EXPECT_EQ(f[1].values[1].name, "Drive");
  EXPECT_EQ(f[2].kind, FieldKind::Integer);
  EXPECT_EQ(f[2].raw_type.bits, 16);
  EXPECT_TRUE(f[2].raw_type.is_signed);
  EXPECT_EQ(f[3].kind, FieldKind::Scaled);
  EXPECT_EQ(f[4].kind, FieldKind::Raw);  // 32 bits at 1e-7: more than a float holds
  EXPECT_EQ(f[4].name, "lat_raw");
  EXPECT_EQ(m.messages.at(0).camel, "Motor");
  const Dbc floats = one(" SG_ Rate : 0|32@1- (1,0) [0|0] \"\" Tester\n", 8, "SIG_VALTYPE_ 291 Rate : 1;\n");
  EXPECT_EQ(buildModel(floats, "user.dbc").messages.at(0).fields.at(0).kind, FieldKind::Float32);
  EXPECT_EQ(smallestInt(40, false).bits, 64);
  EXPECT_EQ(smallestInt(8, true).bits, 8);
}

TEST(CodegenTypes, ValueNamesAreUniqueIdentifiers) {
  const Dbc dbc = one(" SG_ Fix : 0|3@1+ (1,0) [0|7] \"\" Tester\n", 1,
                      "VAL_ 291 Fix 0 \"No fix\" 1 \"3D fix\" 2 \"Reserved\" 3 \"Reserved\" 4 \"--\" ;\n");
  const Model model = buildModel(dbc, "user.dbc");
  const std::vector<EnumValue>& v = model.messages.at(0).fields.at(0).values;
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0].name, "NoFix");
  EXPECT_EQ(v[1].name, "V3DFix");     // an identifier cannot start with a digit
  EXPECT_EQ(v[2].name, "Reserved2");  // the same description twice: told apart by the value
  EXPECT_EQ(v[3].name, "Reserved3");
  EXPECT_EQ(v[4].name, "Value4");     // no letters or digits at all
}

TEST(CodegenTypes, FloatLiteralsAreShortAndReadBackAsTheSameFloat) {
  EXPECT_EQ(floatLiteral(0.1), "0.1f");
  EXPECT_EQ(floatLiteral(-40.0), "-40.0f");
  EXPECT_EQ(floatLiteral(32767.0), "32767.0f");
  EXPECT_EQ(floatLiteral(1e-7), "1e-07f");
  for (const double v : {0.0666666666666667, 0.0002, 3276.7, -6.5536, 1099511627775.0}) {
    const std::string s = floatLiteral(v);
    EXPECT_EQ(std::strtof(s.c_str(), nullptr), static_cast<float>(v)) << s;
  }
  EXPECT_EQ(static_cast<float>(0.0666666666666667), 1.0f / 15.0f);  // the confidence step packs as before
}

TEST(CodegenErrors, NameTheFileLineAndSignalOfWhatCannotBeGeneratedExactly) {
  EXPECT_EQ(errorOf(one(" SG_ D : 0|64@1- (1,0) [0|0] \"\" Tester\n", 8, "SIG_VALTYPE_ 291 D : 2;\n")),
            "user.dbc:3:1: signal MOTOR.D: IEEE double signals are not supported: the generated code is single precision only");
  EXPECT_TRUE(contains(errorOf(one(" SG_ A : 0|8@1+ (1,0) [0|0] \"\" Tester\n", 64)),
                       "user.dbc:2:1: message MOTOR: CAN FD messages (64 bytes) are not supported"));
  EXPECT_TRUE(contains(errorOf(one(" SG_ Page M : 0|4@1- (1,0) [0|0] \"\" Tester\n SG_ A m1 : 8|8@1+ (1,0) [0|0] \"\" Tester\n")),
                       "user.dbc:3:1: signal MOTOR.Page: a multiplexor must be an unsigned integer signal"));
  EXPECT_TRUE(contains(errorOf(one(" SG_ Foo_Bar : 0|8@1+ (1,0) [0|0] \"\" Tester\n SG_ FooBar : 8|8@1+ (1,0) [0|0] \"\" Tester\n")),
                       "user.dbc:4:1: signal MOTOR.FooBar: its field name foo_bar is also that of signal Foo_Bar"));
  EXPECT_TRUE(contains(errorOf(one(" SG_ S : 0|2@1+ (1,0) [0|3] \"\" Tester\n", 1, "VAL_ 291 S 0 \"Off\" 9 \"Nine\" ;\n")),
                       "user.dbc:3:1: signal MOTOR.S: value 9 (\"Nine\") does not fit its 2 bits"));
  EXPECT_TRUE(contains(errorOf(one(" SG_ S : 0|8@1+ (1e-50,0) [0|0] \"\" Tester\n")),
                       "user.dbc:3:1: signal MOTOR.S: factor 1e-50 does not fit single precision"));
}

TEST(CodegenCpp, WritesAHeaderAndASourceNamedByTheOptions) {
  const Dbc dbc = one(" SG_ Speed : 7|16@0- (0.01,0) [-327.68|327.67] \"m/s\" Tester\n", 2);
  const std::vector<GeneratedFile> files = generateCpp(dbc, "dir/user.dbc", {"motor_msgs", "acme::can", "acme", "frame.hpp"});
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].name, "motor_msgs.hpp");
  EXPECT_EQ(files[1].name, "motor_msgs.cpp");
  expectLines(files[0].text, {"from user.dbc", "#include \"frame.hpp\"", "namespace acme::can {", "struct Motor {",
                              "  float speed = 0.0f;"});
  expectLines(files[1].text, {"#include \"acme/motor_msgs.hpp\""});
  EXPECT_FALSE(contains(files[0].text + files[1].text, "double"));
}

TEST(CodegenC, RejectsAPrefixThatIsNotALowerCaseIdentifier) {
  const Dbc dbc = one(" SG_ A : 0|8@1+ (1,0) [0|0] \"\" Tester\n", 1);
  EXPECT_THROW(generateC(dbc, "user.dbc", {"Acme", ""}), std::invalid_argument);
  const std::vector<GeneratedFile> files = generateC(dbc, "user.dbc", {"acme", ""});
  EXPECT_EQ(files.at(0).name, "acme.h");
  expectLines(files.at(0).text, {"typedef struct acme_motor_t {", "#define ACME_MOTOR_FRAME_ID 0x123u"});
  expectLines(files.at(1).text, {"int acme_motor_pack(uint8_t *dst, size_t size, const acme_motor_t *src) {"});
}

TEST(CodegenBench, NamesGroupsAndSignalsByTheirHilAttributesOrTheSnakeCaseOfTheDbcNames) {
  const Dbc dbc = parseDbc("BU_: Bench Firmware\n"
                           "BO_ 1 MOTOR_CMD: 2 Firmware\n SG_ SpeedRpm : 0|16@1- (0.1,0) [0|0] \"rpm\" Bench\n"
                           "BO_ 2 RANGE: 2 Bench\n SG_ DistanceMm : 0|16@1+ (1,0) [0|0] \"mm\" Firmware\n"
                           "BA_DEF_ BO_ \"HilGroup\" STRING;\nBA_DEF_ SG_ \"HilSignal\" STRING;\nBA_DEF_ SG_ \"HilUnit\" STRING;\n"
                           "BA_ \"HilGroup\" BO_ 2 \"laser\";\nBA_ \"HilSignal\" SG_ 2 DistanceMm \"range\";\n"
                           "BA_ \"HilUnit\" SG_ 2 DistanceMm \"m\";\n",
                           "bench.dbc");
  const std::vector<GeneratedFile> files = generateBench(dbc, "bench.dbc", {});
  ASSERT_EQ(files.size(), 3u);
  expectLines(files[0].text, {"  MotorCmd,  // motor_cmd: MOTOR_CMD, firmware → bench",
                              "  Range,  // laser: RANGE, bench → firmware", "kMaxGroupSignals = 1;"});
  expectLines(files[1].text, {"struct Range {", "  double range = 0.0;  // m"});
  expectLines(files[2].text, {"{\"motor_cmd.speed_rpm\", \"rpm\", \"SpeedRpm\"},", "{\"laser.range\", \"m\", \"DistanceMm\"},",
                              "{Group::Range, \"laser\", Direction::ToFirmware, \"RANGE\", kRangeSignals},"});
}

TEST(CodegenBench, RejectsBenchNamesThatAreNotSnakeCaseOrTaken) {
  auto errorFor = [](const std::string& attributes) {
    const Dbc dbc = parseDbc("BU_: Bench Firmware\nBO_ 1 A: 1 Bench\n SG_ X : 0|8@1+ (1,0) [0|0] \"\" Firmware\n"
                             "BO_ 2 B: 1 Bench\n SG_ Y : 0|4@1+ (1,0) [0|0] \"\" Firmware\n SG_ Z : 4|4@1+ (1,0) [0|0] \"\" Firmware\n"
                             "BA_DEF_ BO_ \"HilGroup\" STRING;\nBA_DEF_ SG_ \"HilSignal\" STRING;\n" + attributes,
                             "bench.dbc");
    try {
      generateBench(dbc, "bench.dbc", {});
    } catch (const DbcError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(errorFor("BA_ \"HilGroup\" BO_ 2 \"Bad-Name\";\n"),
            "bench.dbc:4:1: message B: bench name \"Bad-Name\" (HilGroup) must be lower-case letters, digits and '_'");
  EXPECT_EQ(errorFor("BA_ \"HilGroup\" BO_ 2 \"a\";\n"), "bench.dbc:4:1: message B: group name a is also that of message A");
  EXPECT_EQ(errorFor("BA_ \"HilSignal\" SG_ 2 Z \"y\";\n"),
            "bench.dbc:6:1: signal B.Z: bench signal b.y is already another signal of the group");
}

TEST(CodegenBench, TheBuiltInTableKeepsTheBenchsVocabulary) {
  const Dbc dbc = parseDbc(robotDbcText(), "robot.dbc");
  const std::string table = generateBench(dbc, "robot.dbc", {}).at(2).text;
  // Where robot.dbc's own names differ from the bench's, its Hil attributes keep the bench's.
  expectLines(table, {"{\"control.command\", \"\", \"Command\"},", "{\"wheel_cmd.left_rpm\", \"rpm\", \"LeftTargetRpm\"},",
                      "{\"fw_state.balls_stored\", \"\", \"BallsStored\"},",  // the DBC's unit is "balls"
                      "{Group::PoseEst, \"pose\", Direction::FromFirmware, \"POSE_EST\", kPoseEstSignals},"});
}

}  // namespace
}  // namespace hil::fwif::codegen
