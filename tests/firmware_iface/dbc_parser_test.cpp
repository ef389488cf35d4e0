#include "firmware_iface/dbc_parser.hpp"

#include <cctype>

#include <gtest/gtest.h>

#include "firmware_iface/catalogue.hpp"

namespace hil::fwif {
namespace {

TEST(DbcParser, ReadsTheRobotCatalogue) {
  const Dbc dbc = parseDbc(robotDbcText(), "robot.dbc");
  EXPECT_EQ(dbc.version, "hilbench robot catalogue 1");
  EXPECT_EQ(dbc.nodes, (std::vector<std::string>{"Bench", "Firmware"}));
  EXPECT_EQ(dbc.messages.size(), 22u);
  const Message* sync = dbc.find("SYNC");
  ASSERT_NE(sync, nullptr);
  EXPECT_EQ(sync->id, 16u);
  EXPECT_EQ(sync->dlc, 5);
  EXPECT_EQ(sync->signals.at(0).length, 40);
  EXPECT_EQ(dbc.cycleTimeMs(*sync), 0);
  const Message* wheel = dbc.find(128, false);
  ASSERT_NE(wheel, nullptr);
  EXPECT_EQ(wheel->name, "WHEEL_CMD");
  EXPECT_EQ(dbc.cycleTimeMs(*wheel), 5);
  const Signal& left = wheel->signals.at(0);
  EXPECT_TRUE(left.is_signed);
  EXPECT_DOUBLE_EQ(left.factor, 0.1);
  EXPECT_EQ(left.unit, "rpm");
  EXPECT_EQ(left.receivers, (std::vector<std::string>{"Bench"}));
  EXPECT_EQ(dbc.find("FW_STATE")->signals.at(0).values.at(6), "Serve");
  EXPECT_EQ(std::get<std::int64_t>(*dbc.attribute(*sync, "GenMsgSendType")), 1);  // "Event"
  EXPECT_EQ(dbc.find("CAMERA_DETECTION")->comment.substr(0, 17), "One ball detectio");
  EXPECT_DOUBLE_EQ(dbc.find("GNSS_FIX")->signals.at(0).factor, 1e-7);
}

constexpr const char* kOther = R"(VERSION ""
NS_ :
	NS_DESC_
	CM_
BS_: 500 : 12,34
BU_: ECU Logger
VAL_TABLE_ Gears 0 "P" 1 "R" 2 "N" 3 "D" ;
BO_ 2566869221 J1939_EXT: 8 ECU
 SG_ Speed : 7|16@0+ (0.01,0) [0|655.35] "km/h" Logger
 SG_ Temp : 23|8@0- (1,-40) [-168|87] "degC" Logger
 SG_ Ratio : 32|32@1- (1E-005,0) [-1e38|1e38] "" Logger
BO_ 1024 MUXED: 8 ECU
 SG_ Page M : 0|8@1+ (1,0) [0|255] "" Logger
 SG_ A m0 : 8|16@1+ (1,0) [0|65535] "" Logger
 SG_ B m1 : 8|16@1- (0.5,0) [-100|100] "" Logger,ECU
EV_ Env: 0 [0|1] "" 0 1 DUMMY_NODE_VECTOR0 Vector__XXX;
CM_ SG_ 2566869221 Speed "Wheel-based speed";
BA_DEF_ SG_ "GenSigStartValue" FLOAT -1e9 1e9;
BA_DEF_ BO_ "GenMsgCycleTime" INT 0 10000;
BA_DEF_DEF_ "GenMsgCycleTime" 100;
BA_ "GenSigStartValue" SG_ 1024 A 7;
SIG_VALTYPE_ 2566869221 Ratio : 1;
VAL_ 1024 Page 0 "Alpha" 1 "Beta" ;
)";

TEST(DbcParser, ReadsMotorolaSignedFloatMultiplexedAndExtended) {
  const Dbc dbc = parseDbc(kOther, "other.dbc");
  const Message* ext = dbc.find("J1939_EXT");
  ASSERT_NE(ext, nullptr);
  EXPECT_TRUE(ext->extended);
  EXPECT_EQ(ext->id, 0x18FF50E5u);
  EXPECT_EQ(ext->signals[0].order, ByteOrder::Motorola);
  EXPECT_EQ(ext->signals[0].comment, "Wheel-based speed");
  EXPECT_TRUE(ext->signals[1].is_signed);
  EXPECT_DOUBLE_EQ(ext->signals[1].offset, -40.0);
  EXPECT_EQ(ext->signals[2].type, ValueType::Float32);
  EXPECT_DOUBLE_EQ(ext->signals[2].factor, 1e-5);  // CANdb++ writes exponents as 1E-005
  EXPECT_EQ(dbc.cycleTimeMs(*ext), 100);  // the default
  const Message* mux = dbc.find(1024, false);
  ASSERT_NE(mux, nullptr);
  EXPECT_TRUE(mux->signals[0].is_multiplexor);
  EXPECT_EQ(mux->signals[2].mux_value, 1);
  EXPECT_EQ(mux->signals[2].receivers.size(), 2u);
  EXPECT_EQ(mux->signals[0].values.at(1), "Beta");
  EXPECT_EQ(std::get<double>(mux->signals[1].attributes.at("GenSigStartValue")), 7.0);
  EXPECT_EQ(dbc.value_tables.at("Gears").at(3), "D");
}

struct Bad {
  const char* text;
  int line, column;
  const char* reason;      // a part of the message
  bool tolerated = false;  // read with a warning by default; refused only with strict
};

class DbcParserRejects : public ::testing::TestWithParam<Bad> {};

TEST_P(DbcParserRejects, MalformedFilesWithLineColumnAndReason) {
  const Bad& b = GetParam();
  try {
    if (b.tolerated) {
      const Dbc lenient = parseDbc(b.text, "bad.dbc");
      ASSERT_FALSE(lenient.warnings.empty()) << b.text;
      EXPECT_EQ(lenient.warnings[0].line, b.line);
      EXPECT_EQ(lenient.warnings[0].column, b.column);
    }
    parseDbc(b.text, "bad.dbc", DbcOptions{true});
    FAIL() << "accepted: " << b.text;
  } catch (const DbcError& e) {
    EXPECT_EQ(e.file(), "bad.dbc");
    EXPECT_EQ(e.line(), b.line) << e.what();
    EXPECT_EQ(e.column(), b.column) << e.what();
    EXPECT_NE(e.reason().find(b.reason), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.dbc:", 0), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DbcParserRejects,
    ::testing::Values(
        Bad{"BO_ 100 M 8 ECU\n", 1, 11, "expected ':'"},
        Bad{"BO_ 100 M: 8 ECU\n SG_ S : 0|8@2+ (1,0) [0|1] \"\" X\n", 2, 14, "byte order"},
        Bad{"BO_ 100 M: 8 ECU\n SG_ S : 0|8@1+ (1,0) [0|1] \"unit X\n", 2, 29, "unterminated string"},
        Bad{"BO_ 100 M: 8 ECU\nFOO_ 1;\n", 2, 1, "unknown keyword 'FOO_'", true},
        Bad{"BO_ 100 M: 2 ECU\n SG_ S : 8|16@1+ (1,0) [0|1] \"\" X\n", 2, 1, "runs past the end", true},
        Bad{"BO_ 100 M: 2 ECU\n SG_ S : 7|16@0+ (1,0) [0|1] \"\" X\n SG_ T : 0|17@0+ (1,0) [0|1] \"\" X\n", 3, 1,
            "runs past the end", true},
        Bad{"BO_ 100 A: 8 ECU\nBO_ 100 B: 8 ECU\n", 2, 5, "defined twice"},
        Bad{"BO_ 100 A: 8 ECU\nCM_ BO_ 101 \"x\";\n", 2, 9, "names message id 101", true},
        Bad{"BO_ 100 A: 8 ECU\nBA_ \"Nope\" BO_ 100 1;\n", 2, 5, "undefined attribute", true},
        Bad{"BO_ 100 A: 9 ECU\n", 1, 12, "not a CAN or CAN FD length"},
        Bad{"BO_ 2048 A: 8 ECU\n", 1, 5, "does not fit 11 bits", true},
        Bad{"BO_ 100 A: 8 ECU\n SG_ S : 0|8@1+ (0,0) [0|1] \"\" X\n", 2, 1, "factor must not be 0"},
        Bad{" SG_ S : 0|8@1+ (1,0) [0|1] \"\" X\n", 1, 2, "SG_ outside a BO_"},
        Bad{"BO_ 100 A: 8 ECU\n SG_ S m1 : 0|8@1+ (1,0) [0|1] \"\" X\n", 2, 1, "no multiplexor"},
        Bad{"BO_ 100 A: 8 ECU\n SG_ S : 0|8@1+ (1,0) [0|1e999] \"\" X\n", 2, 26, "malformed number"},
        Bad{"BO_ 100 A: 8 ECU\nBO_TX_BU_ 100 : ECU\n", 2, 1, "without its closing ';'", true},
        Bad{"BA_DEF_ BO_ \"GenMsgCycleTime\" INT -100 10000;\nBO_ 100 A: 8 ECU\nBA_ \"GenMsgCycleTime\" BO_ 100 -5;\n", 2, 1,
            "GenMsgCycleTime -5 ms", true},
        Bad{"BO_ 100 A: 8 ECU\n SG_ A M : 0|8@1+ (1,0) [0|1] \"\" X\nSG_MUL_VAL_ 100 A A 1-1;\n", 2, 1, "cycle"}),
    // Named by the reason ("Cases/…/RunsPastTheEnd_4"): the same names in every build.
    [](const ::testing::TestParamInfo<Bad>& param) {
      std::string name;
      bool word_start = true;
      for (const char* c = param.param.reason; *c != '\0'; ++c) {
        const bool alnum = std::isalnum(static_cast<unsigned char>(*c)) != 0;
        if (alnum) name += word_start ? static_cast<char>(std::toupper(static_cast<unsigned char>(*c))) : *c;
        word_start = !alnum;
      }
      return name + "_" + std::to_string(param.index);
    });

TEST(DbcParser, DropsCanDbsIndependentSignalsMessageAndReadsAByteOrderMark) {
  const Dbc dbc = parseDbc("\xEF\xBB\xBF" "BO_ 3221225472 VECTOR__INDEPENDENT_SIG_MSG: 0 Vector__XXX\n"
                           " SG_ Orphan : 0|8@1+ (1,0) [0|0] \"\" Vector__XXX\n"
                           "BO_ 100 M: 8 ECU\n SG_ S : 0|8@1+ (1,0) [0|255] \"\" X\n");
  ASSERT_EQ(dbc.messages.size(), 1u);
  EXPECT_EQ(dbc.messages[0].signals.size(), 1u);
}

TEST(DbcParser, ReadsExtendedMultiplexing) {
  const Dbc dbc = parseDbc("BO_ 100 M: 8 ECU\n SG_ A M : 0|8@1+ (1,0) [0|1] \"\" X\n SG_ B m1M : 8|8@1+ (1,0) [0|1] \"\" X\n"
                           " SG_ C m3 : 16|8@1+ (1,0) [0|1] \"\" X\nSG_MUL_VAL_ 100 C B 3-4, 7-7;\n", "x.dbc", DbcOptions{true});
  const Message& m = dbc.messages.at(0);
  EXPECT_TRUE(m.signals[1].is_multiplexor);
  EXPECT_EQ(m.signals[1].mux_value, 1);
  EXPECT_EQ(m.signals[2].mux_switch, "B");
  EXPECT_EQ(m.signals[2].mux_ranges, (std::vector<MuxRange>{{3, 4}, {7, 7}}));
  EXPECT_EQ(m.multiplexor(), &m.signals[0]);
}

TEST(DbcParser, ReportsAMissingFile) {
  EXPECT_THROW(loadDbc("/nonexistent/x.dbc"), DbcError);
}

}  // namespace
}  // namespace hil::fwif
