#include "firmware_iface/slcan.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include "firmware_iface/can_frame.hpp"
#include "firmware_iface/serial_port.hpp"
#include "firmware_iface/transport.hpp"

namespace hil::fwif {
namespace {

// Why openSerialPort refused `path` ("" when it opened).
std::string refusal(const std::string& path, const std::string& scheme) {
  try {
    ::close(openSerialPort(path, 115200, scheme));
  } catch (const TransportError& e) {
    return e.what();
  }
  return "";
}

TEST(SerialPort, ALineAnotherProgramHoldsIsBusyNotShared) {
  const PtyPair pty = openPtyPair("slcan");
  const int first = openSerialPort(pty.name, 921600, "slcan");
  EXPECT_EQ(refusal(pty.name, "slcan"), "slcan://" + pty.name + ": busy: another process holds it (flock)");
  ::close(first);
  EXPECT_EQ(refusal(pty.name, "slcan"), "");  // free once closed
  ::close(pty.master);
  ::close(pty.slave);
}

TEST(SerialPort, AMissingDeviceOrOneThatIsNoTerminalSaysWhich) {
  EXPECT_EQ(refusal("/dev/hilbench-no-such-tty", "slcan"), "slcan:///dev/hilbench-no-such-tty: open: No such file or directory");
  EXPECT_EQ(refusal("/dev/null", "cobs"), "cobs:///dev/null: not a serial device or pty");
}

TEST(Slcan, EncodesEachFrameKind) {
  CanFrame f;
  f.id = 0x123;
  f.len = 3;
  f.data = {0xDE, 0xAD, 0x01};
  EXPECT_EQ(encodeSlcan(f), "t1233DEAD01\r");
  f.extended = true;
  f.id = 0x1ABCDEF0;
  EXPECT_EQ(encodeSlcan(f), "T1ABCDEF03DEAD01\r");
  f.rtr = true;
  EXPECT_EQ(encodeSlcan(f), "R1ABCDEF03\r");
  CanFrame fd;
  fd.id = 0x7FF;
  fd.fd = true;
  fd.brs = true;
  fd.len = 12;
  EXPECT_EQ(encodeSlcan(fd), "b7FF9000000000000000000000000\r");
}

TEST(Slcan, ParsesFramesWithAndWithoutTimestamps) {
  const SlcanLine a = parseSlcan("t1233DEAD01");
  ASSERT_EQ(a.kind, SlcanLine::Kind::Frame);
  EXPECT_EQ(a.frame.id, 0x123u);
  EXPECT_EQ(a.frame.len, 3);
  EXPECT_EQ(a.frame.data[1], 0xAD);
  EXPECT_EQ(parseSlcan("t1233DEAD01BEEF").kind, SlcanLine::Kind::Frame);
  const SlcanLine r = parseSlcan("r7FF8");
  ASSERT_EQ(r.kind, SlcanLine::Kind::Frame);
  EXPECT_TRUE(r.frame.rtr);
  EXPECT_EQ(r.frame.len, 8);
  EXPECT_EQ(parseSlcan("").kind, SlcanLine::Kind::Ok);
  EXPECT_EQ(parseSlcan("S6").kind, SlcanLine::Kind::Command);
}

TEST(Slcan, RejectsMalformedLines) {
  for (const char* bad : {"t12", "t1239", "t123211", "t12G1AA", "T1FFFFFFF0X", "t8001AA", "T123456789", "?", "1"})
    EXPECT_EQ(parseSlcan(bad).kind, SlcanLine::Kind::Bad) << bad;
}

TEST(Slcan, ReaderSplitsLinesAndBoundsGarbage) {
  SlcanReader reader;
  std::vector<SlcanLine> out;
  reader.feed("t1231A", out);
  EXPECT_TRUE(out.empty());
  reader.feed("A\rO\r\a", out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].kind, SlcanLine::Kind::Frame);
  EXPECT_EQ(out[1].kind, SlcanLine::Kind::Command);
  EXPECT_EQ(out[2].kind, SlcanLine::Kind::Bell);
  out.clear();
  reader.feed(std::string(10000, 'x') + "\rt0010\r", out);  // an endless line is one error
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, SlcanLine::Kind::Bad);
  EXPECT_EQ(out[1].kind, SlcanLine::Kind::Frame);
}

TEST(Slcan, BitrateCodes) {
  EXPECT_EQ(slcanBitrateCode(1000000), 8);
  EXPECT_EQ(slcanBitrateCode(500000), 6);
  EXPECT_EQ(slcanBitrateCode(333333), -1);
}

}  // namespace
}  // namespace hil::fwif
