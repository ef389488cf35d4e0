#include "firmware_iface/frame_log.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/text_file.hpp"
#include "tests/scratch_dir.hpp"

namespace hil::fwif {
namespace {

using namespace hil::time_literals;

std::filesystem::path tempDir() {
  return test_support::scratchDir("frame_log_test", ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

TEST(CanFrameText, CandumpFormRoundTrips) {
  for (const char* text : {"123#DEADBEEF", "12345678#00", "7FF#", "123#R", "321#R4", "00000100##1AABBCCDDEEFF0011", "001##0"}) {
    const auto f = fromCandump(text);
    ASSERT_TRUE(f) << text;
    EXPECT_EQ(toCandump(*f), text);
  }
  for (const char* bad : {"12#00", "800#00", "123#0", "123#GG", "123#001122334455667788", "123##", "123##1001", "123#R9", "123#R44"})
    EXPECT_FALSE(fromCandump(bad)) << bad;
}

TEST(FrameLog, WritesCandumpLinesBothDirectionsAndReadsThemBack) {
  const auto dir = tempDir();
  CanFrame a;
  a.id = 0x80;
  a.len = 2;
  a.data = {0x12, 0x34};
  CanFrame b;
  b.id = 0x1ABCDE;
  b.extended = true;
  {
    FrameLog log({dir / "f.log", dir / "f.wall.log", dir / "f.pcapng"});
    log.write(1_ms, 1'700'000'000'123'456'000, Direction::ToFirmware, a);
    log.write(SimTime::us(2'500'007), 1'700'000'002'000'000'000, Direction::FromFirmware, b);
    EXPECT_EQ(log.frames(), 2u);
  }
  std::ifstream in(dir / "f.log");
  std::string l1, l2;
  std::getline(in, l1);
  std::getline(in, l2);
  EXPECT_EQ(l1, "(0.001000) b2f 080#1234");
  EXPECT_EQ(l2, "(2.500007) f2b 001ABCDE#");
  std::ifstream wall(dir / "f.wall.log");
  std::getline(wall, l1);
  EXPECT_EQ(l1, "(1700000000.123456) b2f 080#1234");
  const auto frames = readCandumpLog(dir / "f.log");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].time, SimTime::us(2'500'007));
  EXPECT_EQ(frames[1].channel, "f2b");
  EXPECT_EQ(frames[1].frame, b);
  // pcapng: section header, two interfaces, two packets; each block's length is a multiple of 4.
  EXPECT_EQ(std::filesystem::file_size(dir / "f.pcapng") % 4, 0u);
  std::filesystem::remove_all(dir);
}

TEST(FrameLog, ALogCutMidLineByAKillReadsToItsLastCompleteLine) {
  const auto dir = tempDir();
  {
    std::ofstream out(dir / "cut.log");
    out << "(0.001000) b2f 080#1234\n(0.002000) f2b 081#56\n(0.003000) b2f 08";  // killed mid-write
  }
  const std::vector<LoggedFrame> frames = readCandumpLog(dir / "cut.log");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].time, SimTime::ms(2));
  // The same cut line followed by more is no cut: it names its line.
  {
    std::ofstream out(dir / "cut.log");
    out << "(0.001000) b2f 080#1234\n(0.003000) b2f 08\n(0.004000) b2f 080#12\n";
  }
  EXPECT_THROW(readCandumpLog(dir / "cut.log"), ConfigError);
  // The writer writes whole lines only: with its chunk unflushed the file holds none of a line.
  {
    FrameLog log({dir / "w.log", {}, {}});
    for (int i = 0; i < 5000; ++i) log.write(SimTime::us(i), 0, Direction::ToFirmware, CanFrame{});
    const std::string partial = readTextFile(dir / "w.log").value_or("");
    EXPECT_TRUE(partial.empty() || partial.back() == '\n') << "a write ended mid-line";
    EXPECT_GT(partial.size(), 0u);  // 5000 lines are more than one 64 KiB chunk
    EXPECT_TRUE(log.flush());
  }
  EXPECT_EQ(readCandumpLog(dir / "w.log").size(), 5000u);
  std::filesystem::remove_all(dir);
}

TEST(FrameLog, ReadingAMalformedLogNamesTheLine) {
  const auto dir = tempDir();
  {
    std::ofstream out(dir / "bad.log");
    out << "(0.001000) b2f 080#1234\n(0.002000) b2f 080#12Z4\n";
  }
  try {
    readCandumpLog(dir / "bad.log");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), (dir / "bad.log").string() + ":2");
  }
  for (const char* line : {"(1.5) b2f 080#12", "(1.000500) b2f 080#12 extra", "(1.000500)b2f 080#12", "1.000500 b2f 080#12",
                           "(99999999999999999.000000) can0 080#12", "(9223372036854.775807) can0 080#12"}) {  // µs overflow
    {
      std::ofstream out(dir / "bad.log");
      out << line << "\n";
    }
    EXPECT_THROW(readCandumpLog(dir / "bad.log"), ConfigError) << line;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hil::fwif
