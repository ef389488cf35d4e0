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

TEST(SignalCodec, CarriesSixtyFourBitUnsignedAndDoubleSignals) {
  const Dbc dbc = one(" SG_ U : 0|64@1+ (1,0) [0|0] \"\" X\n", 8);
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  f.len = 8;
  f.data.fill(0xFF);
  EXPECT_EQ(c.physical(f, 0), 18446744073709551615.0);  // all ones is 2^64 - 1, not -1
  const Dbc d = one(" SG_ D : 0|64@1- (1,0) [0|0] \"\" X\n", 8, "SIG_VALTYPE_ 291 D : 2;\n");
  const SignalCodec cd(d.messages[0]);
  cd.encode(std::vector<double>{-0.1}, f);
  EXPECT_EQ(cd.physical(f, 0), -0.1);
  EXPECT_EQ(f.data[7], 0xBF);  // the sign and exponent byte of -0.1, little-endian
}

TEST(SignalCodec, MultiplexorIsComparedByItsRawValue) {
  const Dbc dbc = one(" SG_ Page M : 0|8@1+ (2,0) [0|510] \"\" X\n SG_ A m1 : 8|8@1+ (1,0) [0|255] \"\" X\n");
  const SignalCodec c(dbc.messages[0]);
  CanFrame f;
  c.encode(std::vector<double>{2.0, 77.0}, f);  // physical 2 is raw 1: A is present
  EXPECT_EQ(f.data[0], 1);
  EXPECT_EQ(c.physical(f, 1), 77.0);
}

TEST(SignalCodec, RejectsSignalIndicesItDoesNotHave) {
  const Dbc dbc = one(" SG_ A : 0|8@1+ (1,0) [0|255] \"\" X\n", 1);
  const SignalCodec c(dbc.messages[0]);
  EXPECT_THROW(c.raw(CanFrame{}, 3), std::out_of_range);
}

// An independent reference: walk the DBC bit numbering one bit at a time.
std::uint64_t referenceRaw(const CanFrame& f, const Signal& s) {
  std::uint64_t v = 0;
  if (s.order == ByteOrder::Intel) {
    for (int k = 0; k < s.length; ++k) {
      const int b = s.start_bit + k;
      v |= static_cast<std::uint64_t>((f.data[static_cast<std::size_t>(b / 8)] >> (b % 8)) & 1) << k;
    }
  } else {
    int b = s.start_bit;  // MSB first, down through the byte, then to bit 7 of the next
    for (int k = s.length - 1; k >= 0; --k) {
      v |= static_cast<std::uint64_t>((f.data[static_cast<std::size_t>(b / 8)] >> (b % 8)) & 1) << k;
      b = (b % 8 == 0) ? b + 15 : b - 1;
    }
  }
  return v;
}

TEST(SignalCodec, AgreesWithABitByBitReferenceForRandomLayouts) {
  Rng rng(21);
  for (int trial = 0; trial < 3000; ++trial) {
    const int dlc = trial % 2 ? 8 : 64;
    const bool motorola = rng.bernoulli(0.5);
    const int length = 1 + static_cast<int>(rng.below(64));
    // A start bit that keeps the signal inside the payload.
    int start;
    if (motorola) {
      const int seq = static_cast<int>(rng.below(static_cast<std::uint64_t>(8 * dlc - length + 1)));  // MSB position
      start = (seq / 8) * 8 + 7 - seq % 8;
    } else {
      start = static_cast<int>(rng.below(static_cast<std::uint64_t>(8 * dlc - length + 1)));
    }
    const Dbc dbc = one(" SG_ S : " + std::to_string(start) + "|" + std::to_string(length) + (motorola ? "@0+" : "@1+") +
                            " (1,0) [0|0] \"\" X\n", dlc);
    const SignalCodec c(dbc.messages[0]);
    CanFrame f;
    f.len = static_cast<std::uint8_t>(dlc);
    f.fd = dlc > 8;
    for (std::size_t i = 0; i < static_cast<std::size_t>(dlc); ++i) f.data[i] = static_cast<std::uint8_t>(rng.below(256));
    ASSERT_EQ(static_cast<std::uint64_t>(c.raw(f, 0)), referenceRaw(f, dbc.messages[0].signals[0]))
        << (motorola ? "Motorola" : "Intel") << " start " << start << " length " << length << " dlc " << dlc;
    // And encoding that value into a zeroed frame sets exactly those bits.
    CanFrame g;
    const double value = static_cast<double>(referenceRaw(f, dbc.messages[0].signals[0]));
    if (length <= 52) {  // exactly representable in a double
      c.encode(std::vector<double>{value}, g);
      ASSERT_EQ(referenceRaw(g, dbc.messages[0].signals[0]), static_cast<std::uint64_t>(value));
    }
  }
}

// A random signal inside byte `byte`: "SG_ NAME IND : start|len@order+ ...", its length in `len`.
std::string signalInByte(Rng& rng, const std::string& name, const std::string& indicator, int byte, int& len) {
  len = 1 + static_cast<int>(rng.below(8));
  const int lo = static_cast<int>(rng.below(static_cast<std::uint64_t>(9 - len)));  // LSB within the byte
  const bool motorola = rng.bernoulli(0.5);
  const int start = 8 * byte + (motorola ? lo + len - 1 : lo);  // Motorola names the MSB
  return " SG_ " + name + indicator + " : " + std::to_string(start) + "|" + std::to_string(len) +
         (motorola ? "@0+" : "@1+") + " (1,0) [0|0] \"\" X\n";
}

std::vector<MuxRange> randomRanges(Rng& rng, int len) {
  std::vector<MuxRange> out;
  const auto top = std::uint64_t{1} << len;
  for (int i = 0, n = 1 + static_cast<int>(rng.below(3)); i < n; ++i) {
    const auto lo = static_cast<std::int64_t>(rng.below(top));
    out.push_back({lo, lo + static_cast<std::int64_t>(rng.below(top - static_cast<std::uint64_t>(lo)))});
  }
  return out;
}

std::string mulVal(const std::string& sig, const std::string& sw, const std::vector<MuxRange>& ranges) {
  std::string s = "SG_MUL_VAL_ 291 " + sig + " " + sw;
  for (std::size_t i = 0; i < ranges.size(); ++i)
    s += (i ? ", " : " ") + std::to_string(ranges[i].lo) + "-" + std::to_string(ranges[i].hi);
  return s + ";\n";
}

bool inRanges(const std::vector<MuxRange>& ranges, std::uint64_t v) {
  for (const MuxRange& r : ranges)
    if (static_cast<std::int64_t>(v) >= r.lo && static_cast<std::int64_t>(v) <= r.hi) return true;
  return false;
}

// Cascaded and multiple-value multiplexing: Top (M) selects Sub (m·M) and Side by ranges, Sub
// selects Leaf; presence and values are checked against the bit-by-bit reference, both ways.
TEST(SignalCodec, ExtendedMultiplexingAgreesWithTheBitByBitReference) {
  Rng rng(23);
  for (int trial = 0; trial < 2000; ++trial) {
    int lt = 0, ls = 0, ll = 0, lside = 0;
    std::string sigs = signalInByte(rng, "Top", " M", 0, lt);
    sigs += signalInByte(rng, "Sub", " m0M", 1, ls);
    sigs += signalInByte(rng, "Leaf", " m0", 2, ll);
    sigs += signalInByte(rng, "Side", " m0", 3, lside);
    const auto r_sub = randomRanges(rng, lt), r_leaf = randomRanges(rng, ls), r_side = randomRanges(rng, lt);
    const Dbc dbc = one(sigs, 4, mulVal("Sub", "Top", r_sub) + mulVal("Leaf", "Sub", r_leaf) + mulVal("Side", "Top", r_side));
    const Message& m = dbc.messages[0];
    const SignalCodec c(m);
    CanFrame f;
    f.len = 4;
    for (std::size_t i = 0; i < 4; ++i) f.data[i] = static_cast<std::uint8_t>(rng.below(256));
    std::vector<double> out(4);
    c.decode(f, out);
    const std::uint64_t top = referenceRaw(f, m.signals[0]), sub = referenceRaw(f, m.signals[1]);
    const bool sub_on = inRanges(r_sub, top), leaf_on = sub_on && inRanges(r_leaf, sub), side_on = inRanges(r_side, top);
    ASSERT_EQ(out[0], static_cast<double>(top)) << sigs;
    ASSERT_EQ(std::isnan(out[1]), !sub_on) << sigs;
    ASSERT_EQ(std::isnan(out[2]), !leaf_on) << sigs;
    ASSERT_EQ(std::isnan(out[3]), !side_on) << sigs;
    if (leaf_on) {
      ASSERT_EQ(out[2], static_cast<double>(referenceRaw(f, m.signals[2]))) << sigs;
    }
    // Encoding writes exactly the selected signals; the others' bits stay 0.
    std::vector<double> in;
    for (int len : {lt, ls, ll, lside}) in.push_back(static_cast<double>(rng.below(std::uint64_t{1} << len)));
    CanFrame g;
    c.encode(in, g);
    const bool e_sub = inRanges(r_sub, static_cast<std::uint64_t>(in[0]));
    const bool e_leaf = e_sub && inRanges(r_leaf, static_cast<std::uint64_t>(in[1]));
    const bool e_side = inRanges(r_side, static_cast<std::uint64_t>(in[0]));
    ASSERT_EQ(referenceRaw(g, m.signals[1]), e_sub ? static_cast<std::uint64_t>(in[1]) : 0u) << sigs;
    ASSERT_EQ(referenceRaw(g, m.signals[2]), e_leaf ? static_cast<std::uint64_t>(in[2]) : 0u) << sigs;
    ASSERT_EQ(referenceRaw(g, m.signals[3]), e_side ? static_cast<std::uint64_t>(in[3]) : 0u) << sigs;
  }
}

TEST(SignalCodec, BitsPastTheMessageEndReadAsZeroAndAreNeverWritten) {
  for (const char* sig : {" SG_ A : 8|16@1+ (1,0) [0|65535] \"\" X\n", " SG_ B : 15|16@0+ (1,0) [0|65535] \"\" X\n"}) {
    const Dbc dbc = one(sig, 2);  // 16 bits from byte 1 of a 2-byte message: 8 of them past its end
    const SignalCodec c(dbc.messages[0]);
    const bool intel = dbc.messages[0].signals[0].order == ByteOrder::Intel;
    CanFrame f;
    c.encode(std::vector<double>{intel ? 43981.0 : 52651.0}, f);  // 0xABCD, 0xCDAB: 0xCD lands in byte 1
    EXPECT_EQ(bytes(f), (std::vector<std::uint8_t>{0x00, 0xCD})) << sig;  // the part inside
    EXPECT_EQ(f.data[2], 0u) << sig;  // never written past the message
    f.data[2] = 0xAA;                 // a longer frame on the bus: still not read
    f.len = 3;
    EXPECT_EQ(c.raw(f, 0), intel ? 0xCD : 0xCD00) << sig;
  }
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
