#include "firmware_iface/catalogue.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "firmware_iface/dbc_parser.hpp"

namespace hil::fwif {
namespace {

TEST(Catalogue, RobotCatalogueCarriesEveryGroup) {
  const Catalogue cat = Catalogue::robot();
  for (const GroupInfo& g : groups()) {
    EXPECT_TRUE(cat.carries(g.group)) << g.name;
    EXPECT_EQ(cat.messageOf(g.group)->name, g.dbc_message);
  }
}

TEST(Catalogue, EncodesAGroupAndDecodesItBack) {
  const Catalogue cat = Catalogue::robot();
  CanFrame f;
  ASSERT_TRUE(cat.encode(Group::WheelCmd, {95.5, -20.2, 7}, f));
  EXPECT_EQ(f.id, 128u);
  EXPECT_EQ(f.len, 5);
  Group g{};
  GroupValues v{};
  ASSERT_EQ(cat.decode(f, g, v), DecodeStatus::Ok);
  EXPECT_EQ(g, Group::WheelCmd);
  EXPECT_NEAR(v[0], 95.5, 0.05);
  EXPECT_NEAR(v[1], -20.2, 0.05);
  EXPECT_EQ(v[2], 7.0);
}

TEST(Catalogue, CountsUnknownIdsAndWrongLengths) {
  const Catalogue cat = Catalogue::robot();
  Group g{};
  GroupValues v{};
  CanFrame f;
  f.id = 0x7FF;
  f.len = 8;
  EXPECT_EQ(cat.decode(f, g, v), DecodeStatus::UnknownId);
  cat.encode(Group::PoseEst, {1, 2, 0.5, 0.3}, f);
  f.len = 7;
  EXPECT_EQ(cat.decode(f, g, v), DecodeStatus::WrongLength);
  f.len = 8;
  f.rtr = true;
  EXPECT_EQ(cat.decode(f, g, v), DecodeStatus::WrongKind);
}

constexpr const char* kUserDbc = R"(BU_: Ctrl
BO_ 513 MOTOR: 8 Ctrl
 SG_ LeftSpeed : 0|16@1- (0.01,0) [-300|300] "rad/s" Bench
 SG_ RightSpeed : 16|16@1- (0.01,0) [-300|300] "rad/s" Bench
 SG_ Spare : 32|8@1+ (1,5) [5|260] "" Bench
BO_ 1537 ODOMETRY: 8 Bench
 SG_ L : 0|32@1- (1,0) [-2147483648|2147483647] "" Ctrl
 SG_ R : 32|32@1- (1,0) [-2147483648|2147483647] "" Ctrl
BO_ 1538 RANGES: 4 Bench
 SG_ Start : 0|16@1+ (1,0) [0|65535] "mm" Ctrl
 SG_ End : 16|16@1+ (1,0) [0|65535] "mm" Ctrl
)";

constexpr const char* kUserMap = R"(version: 1
signals:
  wheel_cmd.left_rpm: MOTOR.LeftSpeed        # rpm → rad/s from the DBC's unit
  wheel_cmd.right_rpm: {signal: MOTOR.RightSpeed}
  encoders.left_counts: {signal: ODOMETRY.L, scale: -1}   # mounted mirrored
  encoders.right_counts: ODOMETRY.R
  laser_start.range: {signal: RANGES.Start, unit: mm}
)";

TEST(Catalogue, BindsAUsersOwnDbcThroughASignalMap) {
  const Catalogue cat(parseDbc(kUserDbc, "user.dbc"), parseSignalMap(kUserMap, "user.yaml"));
  EXPECT_TRUE(cat.carries(Group::Encoders));
  EXPECT_FALSE(cat.carries(Group::PoseEst));
  CanFrame f;
  EXPECT_FALSE(cat.encode(Group::PoseEst, {}, f));
  // The firmware sends 10 rad/s on the left: the bench reads rpm.
  ASSERT_TRUE(parseDbc(kUserDbc).find("MOTOR") != nullptr);
  const Dbc dbc = parseDbc(kUserDbc);
  SignalCodec motor(*dbc.find("MOTOR"));
  motor.encode(std::vector<double>{10.0, -5.0, 5.0}, f);
  Group g{};
  GroupValues v{};
  ASSERT_EQ(cat.decode(f, g, v), DecodeStatus::Ok);
  EXPECT_EQ(g, Group::WheelCmd);
  EXPECT_NEAR(v[0], 10.0 * 60 / (2 * M_PI), 0.01);
  EXPECT_NEAR(v[1], -5.0 * 60 / (2 * M_PI), 0.01);
  EXPECT_TRUE(std::isnan(v[2]));  // the counter is not bound
  // Encoders go out mirrored on the left; the laser in millimetres.
  ASSERT_TRUE(cat.encode(Group::Encoders, {1234, 99}, f));
  SignalCodec odo(*dbc.find("ODOMETRY"));
  EXPECT_EQ(odo.raw(f, 0), -1234);
  EXPECT_EQ(odo.raw(f, 1), 99);
  ASSERT_TRUE(cat.encode(Group::LaserStart, {0.25, 0, 0}, f));
  EXPECT_EQ(f.id, 1538u);
  EXPECT_EQ(SignalCodec(*dbc.find("RANGES")).raw(f, 0), 250);
}

std::string errorOf(const std::string& map_yaml) {
  try {
    Catalogue cat(parseDbc(kUserDbc, "user.dbc"), parseSignalMap(map_yaml, "m.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Catalogue, RejectsMapsThatCannotWorkNamingTheLine) {
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  wheel_cmd.left_rpm: MOTOR.LeftSpeed\n  wheel.nope: MOTOR.RightSpeed\n"),
            "m.yaml:4:3: signals.wheel.nope: not a bench signal (see docs/signal_map.md)");
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  wheel_cmd.left_rpm: MOTR.LeftSpeed\n"),
            "m.yaml:3: signals.wheel_cmd.left_rpm: the DBC has no message MOTR");
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  wheel_cmd.left_rpm: MOTOR.Left\n"),
            "m.yaml:3: signals.wheel_cmd.left_rpm: message MOTOR has no signal Left");
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  wheel_cmd.left_rpm: MOTOR.LeftSpeed\n  wheel_cmd.right_rpm: ODOMETRY.R\n"),
            "m.yaml:4: signals.wheel_cmd.right_rpm: group wheel_cmd is already bound to MOTOR; a group maps onto one message");
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  wheel_cmd.left_rpm: {signal: MOTOR.LeftSpeed, unit: furlong}\n"),
            "m.yaml:3: signals.wheel_cmd.left_rpm.unit: cannot convert rpm to furlong (give scale: instead)");
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  encoders.left_counts: ODOMETRY.L\n"),
            "signals.wheel_cmd: the firmware's wheel command must be bound: the bench cannot drive without it");
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  wheel_cmd.left_rpm: {signal: MOTOR.LeftSpeed, gain: 2}\n"),
            "m.yaml:3:49: signals.wheel_cmd.left_rpm.gain: unknown key (expected one of: signal, scale, offset, unit)");
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  wheel_cmd.left_rpm: {signal: MOTOR.LeftSpeed, scale: big}\n"),
            "m.yaml:3:56: signals.wheel_cmd.left_rpm.scale: expected a number, got 'big'");
  EXPECT_EQ(errorOf("version: 1\nsignals:\n  wheel_cmd.left_rpm: M.L\n  wheel_cmd.left_rpm: M.R\n"),
            "m.yaml:4:3: signals.wheel_cmd.left_rpm: given twice (only one would count)");
  EXPECT_EQ(errorOf("version: 2\nsignals: {}\n"), "m.yaml:1:10: version: must be 1");
  EXPECT_NE(errorOf("version: 1\nsignals: [\n").find("m.yaml:"), std::string::npos);
}

TEST(Catalogue, UnknownUnitPairsNeedAnExplicitScale) {
  const std::string dbc = "BO_ 1 M: 4 F\n SG_ L : 0|16@1- (1,0) [-1000|1000] \"U/min\" B\n"
                          " SG_ R : 16|16@1- (1,0) [-1000|1000] \"U/min\" B\n";
  auto build = [&](const std::string& map) { return Catalogue(parseDbc(dbc), parseSignalMap(map, "m.yaml")); };
  EXPECT_THROW(build("version: 1\nsignals:\n  wheel_cmd.left_rpm: M.L\n"), ConfigError);
  EXPECT_NO_THROW(build("version: 1\nsignals:\n  wheel_cmd.left_rpm: {signal: M.L, scale: 1}\n"));
}

TEST(Catalogue, ConvertsTheUnitsItKnows) {
  EXPECT_NEAR(*unitFactor("rpm", "rad/s"), 2 * M_PI / 60, 1e-15);
  EXPECT_NEAR(*unitFactor("rad/s", "rpm"), 60 / (2 * M_PI), 1e-12);
  EXPECT_EQ(*unitFactor("m", "mm"), 1000.0);
  EXPECT_FALSE(unitFactor("m", "rpm"));
}

}  // namespace
}  // namespace hil::fwif

namespace hil::fwif {
namespace {

TEST(SignalMapDoc, ListsEveryBenchSignal) {
  std::ifstream in(std::string(HIL_SOURCE_DIR) + "/docs/signal_map.md");
  ASSERT_TRUE(in) << "docs/signal_map.md missing";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int rows = 0;
  for (const GroupInfo& g : groups())
    for (const BenchSignal& s : g.signals) {
      const std::string row = "| `" + std::string(s.name) + "` | " + (s.unit.empty() ? "—" : std::string(s.unit)) +
                              " | " + (g.direction == Direction::ToFirmware ? "bench → firmware" : "firmware → bench") +
                              " | `" + std::string(g.dbc_message) + "." + std::string(s.dbc_signal) + "` |";
      EXPECT_NE(doc.find(row), std::string::npos) << "docs/signal_map.md lacks: " << row;
      ++rows;
    }
  std::size_t listed = 0;  // rows of the bench-signal table: they have a direction column
  for (const char* dir : {" | bench → firmware | ", " | firmware → bench | "})
    for (std::size_t at = doc.find(dir); at != std::string::npos; at = doc.find(dir, at + 1)) ++listed;
  EXPECT_EQ(listed, static_cast<std::size_t>(rows));  // and no signal the code does not have
}

}  // namespace
}  // namespace hil::fwif
