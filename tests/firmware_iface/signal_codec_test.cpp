#include "firmware_iface/signal_codec.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/random.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/dbc_parser.hpp"

namespace hil::fwif {
namespace {

Dbc one(const std::string& signals, int dlc = 8, const std::string& extra = "") {
  return parseDbc("BO_ 291 M: " + std::to_string(dlc) + " ECU\n" + signals + extra);
}

std::vector<std::uint8_t> bytes(const CanFrame& f) { return {f.data.begin(), f.data.begin() + f.len}; }

TEST(SignalCodec, PacksIntelLittleEndian) {
  const Dbc dbc = one(" SG_ A : 0|12@1+ (1,0) [0|4095] \"\" X\n SG_ B : 12|4@1+ (1,0) [0|15] \"\" X\n", 2);
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  c.encode(std::vector<double>{0xABC, 0x5}, f);
  EXPECT_EQ(bytes(f), (std::vector<std::uint8_t>{0xBC, 0x5A}));
  EXPECT_EQ(f.id, 291u);
  EXPECT_EQ(c.raw(f, 0), 0xABC);
}

TEST(SignalCodec, PacksMotorolaBigEndianFromTheMsb) {
  // Start bit 7 is byte 0's MSB; 12 bits run through byte 0 and the top of byte 1.
  const Dbc dbc = one(" SG_ A : 7|12@0+ (1,0) [0|4095] \"\" X\n SG_ B : 11|4@0+ (1,0) [0|15] \"\" X\n", 2);
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  c.encode(std::vector<double>{0xABC, 0x5}, f);
  EXPECT_EQ(bytes(f), (std::vector<std::uint8_t>{0xAB, 0xC5}));
  std::vector<double> out(2);
  c.decode(f, out);
  EXPECT_EQ(out[0], 0xABC);
  EXPECT_EQ(out[1], 0x5);
}

TEST(SignalCodec, ScalesSignedValuesWithOffset) {
  const Dbc dbc = one(" SG_ T : 0|8@1- (0.5,-10) [-74|53.5] \"degC\" X\n", 1);
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  c.encode(std::vector<double>{-20.0}, f);  // raw (-20 + 10) / 0.5 = -20 = 0xEC
  EXPECT_EQ(f.data[0], 0xEC);
  EXPECT_EQ(c.raw(f, 0), -20);
  EXPECT_DOUBLE_EQ(c.physical(f, 0), -20.0);
}

TEST(SignalCodec, SaturatesAndCountsValuesThatDoNotFit) {
  const Dbc dbc = one(" SG_ U : 0|8@1+ (1,0) [0|255] \"\" X\n SG_ S : 8|8@1- (1,0) [-128|127] \"\" X\n", 2);
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  EXPECT_EQ(c.encode(std::vector<double>{300.0, -500.0}, f), 2);
  EXPECT_EQ(c.raw(f, 0), 255);
  EXPECT_EQ(c.raw(f, 1), -128);
  EXPECT_EQ(c.encode(std::vector<double>{std::nan(""), 127.0}, f), 0);
  EXPECT_EQ(c.raw(f, 0), 0);
  EXPECT_EQ(c.raw(f, 1), 127);
}

TEST(SignalCodec, CarriesIeeeFloats) {
  const Dbc dbc = one(" SG_ F : 0|32@1- (1,0) [0|0] \"\" X\n SG_ D : 39|32@0- (1,0) [0|0] \"\" X\n", 8,
                      "SIG_VALTYPE_ 291 F : 1;\n");
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  c.encode(std::vector<double>{-1.5, 0.0}, f);
  EXPECT_EQ(bytes(f)[3], 0xBF);  // -1.5f = 0xBFC00000, little-endian
  EXPECT_EQ(bytes(f)[2], 0xC0);
  EXPECT_DOUBLE_EQ(c.physical(f, 0), -1.5);
}

TEST(SignalCodec, MultiplexedSignalsAppearOnlyUnderTheirSelector) {
  const Dbc dbc = one(" SG_ Page M : 0|8@1+ (1,0) [0|255] \"\" X\n SG_ A m0 : 8|16@1+ (1,0) [0|65535] \"\" X\n"
                      " SG_ B m1 : 8|16@1- (0.5,0) [-100|100] \"\" X\n");
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  c.encode(std::vector<double>{1.0, 999.0, -12.5}, f);
  std::vector<double> out(3);
  c.decode(f, out);
  EXPECT_EQ(out[0], 1.0);
  EXPECT_TRUE(std::isnan(out[1]));
  EXPECT_EQ(out[2], -12.5);
  c.encode(std::vector<double>{0.0, 999.0, -12.5}, f);
  c.decode(f, out);
  EXPECT_EQ(out[1], 999.0);
  EXPECT_TRUE(std::isnan(out[2]));
}

TEST(SignalCodec, HandlesCanFdPayloads) {
  const Dbc dbc = one(" SG_ Far : 400|16@1+ (1,0) [0|65535] \"\" X\n SG_ Mot : 487|12@0+ (1,0) [0|4095] \"\" X\n", 64);
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  c.encode(std::vector<double>{0xBEEF, 0xABC}, f);
  EXPECT_TRUE(f.fd);
  EXPECT_EQ(f.len, 64);
  EXPECT_EQ(f.data[50], 0xEF);
  EXPECT_EQ(f.data[51], 0xBE);
  EXPECT_EQ(f.data[60], 0xAB);
  EXPECT_EQ(f.data[61], 0xC0);
  EXPECT_EQ(c.raw(f, 0), 0xBEEF);
  EXPECT_EQ(c.raw(f, 1), 0xABC);
}

TEST(SignalCodec, RoundTripsEveryRobotMessageWithinHalfAStep) {
  const Dbc dbc = parseDbc(robotDbcText());
  Rng rng(11);
  for (const Message& m : dbc.messages) {
    const SignalCodec c(m);
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> in, out(m.signals.size());
      for (const Signal& s : m.signals) in.push_back(rng.uniform(s.minimum, s.maximum));
      CanFrame f;
      EXPECT_EQ(c.encode(in, f), 0) << m.name;
      c.decode(f, out);
      for (std::size_t i = 0; i < in.size(); ++i)
        EXPECT_LE(std::abs(out[i] - in[i]), 0.5 * m.signals[i].factor * (1 + 1e-9)) << m.name << "." << m.signals[i].name;
    }
  }
}

}  // namespace
}  // namespace hil::fwif
