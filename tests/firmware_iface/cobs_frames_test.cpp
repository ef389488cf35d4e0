#include "firmware_iface/cobs_frames.hpp"

#include <gtest/gtest.h>

namespace hil::fwif {
namespace {

std::string bytes(std::initializer_list<int> b) {
  std::string s;
  for (int x : b) s.push_back(static_cast<char>(x));
  return s;
}

CanFrame classic(std::uint32_t id, std::initializer_list<std::uint8_t> data) {
  CanFrame f;
  f.id = id;
  f.len = static_cast<std::uint8_t>(data.size());
  std::copy(data.begin(), data.end(), f.data.begin());
  return f;
}

TEST(CobsFrames, Crc16IsCcittFalse) {
  const std::string check = "123456789";
  EXPECT_EQ(crc16Ccitt({reinterpret_cast<const std::uint8_t*>(check.data()), check.size()}), 0x29B1);
}

// The vectors of docs/link_framing.md, worked out by hand from its rules.
TEST(CobsFrames, EncodesTheDocumentsVectors) {
  std::string out;
  EXPECT_EQ(encodeCobsPackets(std::vector{classic(0x123, {0xDE, 0xAD, 0x01})}, out), 1u);
  EXPECT_EQ(out, bytes({0x08, 0x23, 0x19, 0xDE, 0xAD, 0x01, 0x1A, 0x2C, 0x00}));
  CanFrame remote;
  remote.extended = remote.rtr = true;
  remote.id = 0x1ABCDEF0;
  remote.len = 2;
  out.clear();
  EXPECT_EQ(encodeCobsPackets(std::vector{remote, classic(0x010, {})}, out), 1u);
  EXPECT_EQ(out, bytes({0x01, 0x08, 0x90, 0x03, 0xF0, 0xDE, 0xBC, 0x1A, 0x10, 0x03, 0x50, 0x01, 0x00}));
}

TEST(CobsFrames, RoundTripsEveryKindInOneStream) {
  std::vector<CanFrame> frames;
  for (int i = 0; i < 40; ++i) {
    CanFrame f = classic(static_cast<std::uint32_t>(i * 37 % 0x800), {});
    f.len = static_cast<std::uint8_t>(i % 9);
    for (int k = 0; k < f.len; ++k) f.data[k] = static_cast<std::uint8_t>(k * i);  // zeros included
    f.extended = i % 5 == 1;
    if (f.extended) f.id = 0x1FFFF000u + static_cast<std::uint32_t>(i);
    if (i % 7 == 3) f.rtr = true, f.data = {};  // a remote request carries its length, no data
    if (i % 11 == 4) f.rtr = false, f.fd = true, f.brs = i % 2 == 0, f.len = 64;
    frames.push_back(f);
  }
  std::string wire;
  const std::size_t packets = encodeCobsPackets(frames, wire);
  EXPECT_GT(packets, 1u);  // more than 254 bytes: split at record boundaries
  CobsReader reader;
  std::vector<CanFrame> back;
  // Fed a byte at a time, as a USART delivers it.
  for (char c : wire) EXPECT_EQ(reader.feed(std::string_view(&c, 1), back).bad_packets, 0u);
  ASSERT_EQ(back.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(back[i], frames[i]) << i;
}

TEST(CobsFrames, DropsACorruptPacketWholeAndResynchronisesAtTheNextZero) {
  std::string wire;
  encodeCobsPackets(std::vector{classic(0x100, {1, 2, 3, 4, 5, 6, 7, 8}), classic(0x101, {9})}, wire);
  const std::size_t first_end = wire.size();
  encodeCobsPackets(std::vector{classic(0x102, {0x42})}, wire);
  wire[3] ^= 0x10;  // one flipped bit in the first packet's data
  CobsReader reader;
  std::vector<CanFrame> back;
  const CobsReader::Result r = reader.feed(wire, back);
  EXPECT_EQ(r.bad_packets, 1u);
  ASSERT_EQ(back.size(), 1u);  // neither frame of the corrupt packet, the next one intact
  EXPECT_EQ(back[0], classic(0x102, {0x42}));
  EXPECT_GT(first_end, 0u);
}

TEST(CobsFrames, CountsEachKindOfBadPacketOnce) {
  CobsReader reader;
  std::vector<CanFrame> back;
  EXPECT_EQ(reader.feed(bytes({0x00, 0x00}), back).bad_packets, 0u);           // empty packets: resynchronisation
  EXPECT_EQ(reader.feed(bytes({0x03, 0x11, 0x22, 0x00}), back).bad_packets, 1u);  // too short for a CRC
  EXPECT_EQ(reader.feed(bytes({0x09, 0x01, 0x02, 0x03, 0x00}), back).bad_packets, 1u);  // a code past the end
  // A record cut short: a header promising 8 bytes with 1 behind it (and a right CRC).
  std::vector<std::uint8_t> cut{0x00, 0x41, 0x07};
  const std::uint16_t crc = crc16Ccitt(cut);
  std::string wire = bytes({0x01});  // COBS by hand: 00 → code 1
  wire += bytes({0x05, 0x41, 0x07, crc >> 8, crc & 0xFF, 0x00});
  EXPECT_EQ(reader.feed(wire, back).bad_packets, 1u);
  EXPECT_EQ(reader.feed(std::string(300, '\x05') + '\0', back).bad_packets, 1u);  // past the longest packet
  EXPECT_TRUE(back.empty());
}

}  // namespace
}  // namespace hil::fwif
