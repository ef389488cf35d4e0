// The bench's serial framings (firmware_iface: slcan.cpp, cobs_frames.cpp) and the STM32F4
// firmware's (firmware/targets/stm32f4/link_codecs.cpp) are written apart against
// docs/link_framing.md; here each reads what the other writes, byte for byte as a USART would
// deliver it, and both meet the document's vectors.

#include <gtest/gtest.h>

#include <vector>

#include "firmware/targets/stm32f4/link_codecs.hpp"
#include "firmware_iface/cobs_frames.hpp"
#include "firmware_iface/slcan.hpp"

namespace hil::fwif {
namespace {

std::vector<CanFrame> classicFrames() {
  std::vector<CanFrame> frames;
  for (int i = 0; i < 30; ++i) {
    CanFrame f;
    f.extended = i % 4 == 3;
    f.id = f.extended ? 0x18DAF100u + static_cast<std::uint32_t>(i) : static_cast<std::uint32_t>(0x010 + i * 61 % 0x7F0);
    f.len = static_cast<std::uint8_t>(i % 9);
    for (int k = 0; k < f.len; ++k) f.data[k] = static_cast<std::uint8_t>(i % 3 == 0 ? 0 : k * 31 + i);  // zeros too
    frames.push_back(f);
  }
  return frames;
}

fw::Frame toFirmware(const CanFrame& f) {
  fw::Frame out;
  out.id = f.id;
  out.extended = f.extended;
  out.len = f.len;
  for (int k = 0; k < f.len; ++k) out.data[k] = f.data[k];
  return out;
}

void expectSame(const fw::Frame& a, const CanFrame& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.extended, b.extended);
  ASSERT_EQ(a.len, b.len);
  for (int k = 0; k < a.len; ++k) EXPECT_EQ(a.data[k], b.data[k]);
}

TEST(SerialFramings, TheFirmwareReadsTheBenchsBinaryPacketsOneByteAtATime) {
  const auto frames = classicFrames();
  std::string wire(1, '\0');  // the stream's opening delimiter
  encodeCobsPackets(frames, wire);
  stm32::CobsDecoder decoder;
  std::vector<fw::Frame> got;
  for (char c : wire) {
    if (!decoder.push(static_cast<std::uint8_t>(c))) continue;
    for (fw::Frame f; decoder.next(f);) got.push_back(f);
  }
  EXPECT_EQ(decoder.badPackets(), 0u);
  ASSERT_EQ(got.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) expectSame(got[i], frames[i]);
}

TEST(SerialFramings, TheBenchReadsTheFirmwaresBinaryFrames) {
  const auto frames = classicFrames();
  std::string wire;
  for (const CanFrame& f : frames) {
    std::uint8_t bytes[stm32::kCobsMaxFrame];
    const int n = stm32::encodeCobs(toFirmware(f), bytes);
    ASSERT_LE(n, stm32::kCobsMaxFrame);
    wire.append(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(n));
  }
  CobsReader reader;
  std::vector<CanFrame> got;
  EXPECT_EQ(reader.feed(wire, got).bad_packets, 0u);
  EXPECT_EQ(got, frames);
}

TEST(SerialFramings, TheBenchReadsTheFirmwaresBatchedPacketsAndAFullPacketRefusesTheNextFrame) {
  std::vector<CanFrame> frames;
  for (int round = 0; round < 4; ++round)
    for (const CanFrame& f : classicFrames()) frames.push_back(f);
  stm32::CobsPacker packet;
  std::string wire;
  std::size_t packets = 0;
  const auto send = [&] {
    std::uint8_t bytes[stm32::CobsPacker::kMaxPacket];
    const int n = packet.finish(bytes);
    ASSERT_LE(n, stm32::CobsPacker::kMaxPacket);
    wire.append(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(n));
    ++packets;
  };
  for (const CanFrame& f : frames) {
    if (packet.add(toFirmware(f))) continue;
    send();
    ASSERT_TRUE(packet.empty());
    ASSERT_TRUE(packet.add(toFirmware(f)));
  }
  send();
  std::uint8_t none[stm32::CobsPacker::kMaxPacket];
  EXPECT_EQ(packet.finish(none), 0);  // an empty packet is never sent
  EXPECT_GE(packets, 3u);
  EXPECT_LT(packets, frames.size() / 10);
  CobsReader reader;
  std::vector<CanFrame> got;
  EXPECT_EQ(reader.feed(wire, got).bad_packets, 0u);
  EXPECT_EQ(got, frames);
}

TEST(SerialFramings, AFullPacketWithoutZerosIsOneRunOf254BytesAndTheBenchReadsIt) {
  // 25 records of 10 bytes and one of 2 fill the 252 bytes of records; id 0x1FF and non-zero data
  // put no zero in them. A data byte is sought whose CRC has none either: then COBS writes the
  // whole packet as one run, code 0xFF, the longest there is.
  for (int v = 1; v < 256; ++v) {
    std::vector<CanFrame> frames;
    stm32::CobsPacker packet;
    for (int i = 0; i < 26; ++i) {
      CanFrame f;
      f.id = 0x1FF;
      f.len = i < 25 ? 8 : 0;
      for (int k = 0; k < f.len; ++k) f.data[k] = static_cast<std::uint8_t>(v);
      ASSERT_TRUE(packet.add(toFirmware(f)));
      frames.push_back(f);
    }
    CanFrame one_more;
    one_more.id = 0x1FF;
    EXPECT_FALSE(packet.add(toFirmware(one_more)));  // 252 bytes of records: full
    std::uint8_t bytes[stm32::CobsPacker::kMaxPacket];
    const int n = packet.finish(bytes);
    if (bytes[0] != 0xFF) continue;  // this CRC holds a zero byte: try the next data
    ASSERT_EQ(n, stm32::CobsPacker::kMaxPacket);  // code, 254 bytes, delimiter
    CobsReader reader;
    std::vector<CanFrame> got;
    EXPECT_EQ(reader.feed(std::string(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(n)), got).bad_packets, 0u);
    EXPECT_EQ(got, frames);
    return;
  }
  FAIL() << "no data byte gives a CRC without a zero byte";
}

TEST(SerialFramings, BothMeetTheDocumentsVector) {
  fw::Frame f;
  f.id = 0x123;
  f.len = 3;
  f.data[0] = 0xDE, f.data[1] = 0xAD, f.data[2] = 0x01;
  std::uint8_t bytes[stm32::kCobsMaxFrame];
  const int n = stm32::encodeCobs(f, bytes);
  const std::vector<std::uint8_t> expected{0x08, 0x23, 0x19, 0xDE, 0xAD, 0x01, 0x1A, 0x2C, 0x00};
  EXPECT_EQ(std::vector<std::uint8_t>(bytes, bytes + n), expected);
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(stm32::crc16Ccitt(check, 9), 0x29B1);
}

TEST(SerialFramings, TheFirmwareReadsTheDocumentsSecondVector) {
  // 1ABCDEF0#R2 (extended remote) then 010#: the remote request has no fw::Frame, the second does.
  const std::vector<std::uint8_t> wire{0x01, 0x08, 0x90, 0x03, 0xF0, 0xDE, 0xBC, 0x1A, 0x10, 0x03, 0x50, 0x01, 0x00};
  stm32::CobsDecoder decoder;
  std::vector<fw::Frame> got;
  for (std::uint8_t b : wire)
    if (decoder.push(b))
      for (fw::Frame f; decoder.next(f);) got.push_back(f);
  EXPECT_EQ(decoder.badPackets(), 0u);
  EXPECT_EQ(decoder.unsupported(), 1u);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 0x010u);
  EXPECT_EQ(got[0].len, 0);
}

TEST(SerialFramings, TheFirmwareNeverHandsOutFramesOfARejectedPacket) {
  stm32::CobsDecoder decoder;
  fw::Frame f;
  // Bytes that decode (a wrong CRC, a packet too short, a code past the end), each then asked for frames.
  for (const std::vector<std::uint8_t>& bad : {std::vector<std::uint8_t>{0x05, 0x23, 0x19, 0xDE, 0xAD, 0x00},
                                                std::vector<std::uint8_t>{0x03, 0x23, 0x19, 0x00},
                                                std::vector<std::uint8_t>{0x04, 0x10, 0x00}}) {
    for (std::uint8_t b : bad) EXPECT_FALSE(decoder.push(b));
    EXPECT_FALSE(decoder.next(f));
  }
  EXPECT_EQ(decoder.badPackets(), 3u);
  // A record no bus carries, with a right CRC, makes the whole packet corrupt: a classic (short
  // form) frame of length code 9, 12 bytes, after a good record.
  std::vector<std::uint8_t> p{0x23, 0x19, 0xDE, 0xAD, 0x01, 0x23, 0x49};  // 123#DEAD01, then id 0x123 code 9
  for (int k = 0; k < 12; ++k) p.push_back(static_cast<std::uint8_t>(0x11 + k));
  const std::uint16_t crc = crc16Ccitt(p);
  p.push_back(static_cast<std::uint8_t>(crc >> 8));
  p.push_back(static_cast<std::uint8_t>(crc));
  std::vector<std::uint8_t> cobs{0};  // COBS by the rule: each run after its length + 1
  std::size_t code_at = 0;
  for (std::uint8_t b : p) {
    if (b == 0) {
      code_at = cobs.size();
      cobs.push_back(0);
    } else {
      cobs.push_back(b);
    }
    cobs[code_at] = static_cast<std::uint8_t>(cobs.size() - code_at);
  }
  cobs.push_back(0);
  for (std::uint8_t b : cobs) EXPECT_FALSE(decoder.push(b));
  EXPECT_FALSE(decoder.next(f));
  EXPECT_EQ(decoder.badPackets(), 4u);
  CobsReader bench;  // the bench's reader agrees
  std::vector<CanFrame> frames;
  EXPECT_EQ(bench.feed({reinterpret_cast<const char*>(cobs.data()), cobs.size()}, frames).bad_packets, 1u);
  EXPECT_TRUE(frames.empty());
}

TEST(SerialFramings, AnSlcanReaderNeverTakesABinaryStreamForACommand) {
  std::string wire(1, '\0');
  CanFrame f;
  f.id = 0x00D;  // 0x0D bytes in the packet: SLCAN's line end
  f.len = 2;
  f.data[0] = 0x0D, f.data[1] = 0x0D;
  encodeCobsPackets(std::vector<CanFrame>{f}, wire);
  stm32::SlcanDecoder slcan;
  fw::Frame out;
  for (char c : wire) EXPECT_NE(slcan.push(static_cast<std::uint8_t>(c), out), stm32::SlcanDecoder::Got::Command);
}

TEST(SerialFramings, TheFirmwareDropsACorruptPacketWholeAndSkipsFramesItCannotHold) {
  CanFrame remote;
  remote.rtr = true;
  remote.id = 0x321;
  remote.len = 4;
  std::vector<CanFrame> frames = classicFrames();
  frames.resize(3);
  frames.insert(frames.begin() + 1, remote);
  std::string good, bad;
  encodeCobsPackets(frames, good);
  encodeCobsPackets(std::vector<CanFrame>(frames.begin(), frames.begin() + 1), bad);
  bad[2] = static_cast<char>(bad[2] ^ 0x04);
  stm32::CobsDecoder decoder;
  std::vector<fw::Frame> got;
  for (char c : bad + good) {
    if (!decoder.push(static_cast<std::uint8_t>(c))) continue;
    for (fw::Frame f; decoder.next(f);) got.push_back(f);
  }
  EXPECT_EQ(decoder.badPackets(), 1u);
  EXPECT_EQ(decoder.unsupported(), 1u);  // the remote request: fw::Frame is a classic data frame
  ASSERT_EQ(got.size(), 3u);
  expectSame(got[0], frames[0]);
  expectSame(got[1], frames[2]);
}

TEST(SerialFramings, SlcanLinesReadEachWay) {
  for (const CanFrame& f : classicFrames()) {
    const std::string line = encodeSlcan(f);
    stm32::SlcanDecoder decoder;
    fw::Frame got;
    stm32::SlcanDecoder::Got kind = stm32::SlcanDecoder::Got::Nothing;
    for (char c : line) kind = decoder.push(static_cast<std::uint8_t>(c), got);
    ASSERT_EQ(kind, stm32::SlcanDecoder::Got::Frame) << line;
    expectSame(got, f);
    char text[stm32::kSlcanMaxLine];
    const int n = stm32::encodeSlcan(toFirmware(f), text);
    EXPECT_EQ(std::string(text, static_cast<std::size_t>(n)), line);
  }
}

}  // namespace
}  // namespace hil::fwif
