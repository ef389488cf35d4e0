// NMEA 0183 output (bench/nmea.hpp, bench/nmea_output.hpp): sentences with the right fields and
// checksums, and a writer that turns the GNSS frames on their way to the firmware into sentences
// on a pseudo-terminal a reader opens by the path the port gives — beside the link or instead of
// it, with the receiver's velocity noise, damaged where a gnss garbage fault is open.
#include "bench/nmea.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "bench/nmea_output.hpp"
#include "fault_injection/injector.hpp"
#include "firmware_iface/catalogue.hpp"
#include "plant/truth.hpp"

namespace hil::bench {
namespace {

TEST(Nmea, ChecksumsTheClassicGgaExampleAs47) {
  EXPECT_EQ(nmeaChecksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), 0x47);
}

TEST(Nmea, WritesGgaWithDegreesAndMinutesQualitySatellitesHdopAndHeight) {
  const NmeaFix fix{.t = SimTime::zero(), .lat_deg = 41.9, .lon_deg = 123.4, .height_m = 50.0, .quality = 2, .satellites = 14, .hdop = 0.9};
  EXPECT_EQ(nmeaSentence(NmeaSentence::Gga, fix), "$GNGGA,080000.00,4154.00000,N,12324.00000,E,2,14,0.9,50.0,M,0.0,M,,*72\r\n");
}

// 61 261.5 s after the epoch is 01:01:01.50 on the next day; south and west get their letters.
TEST(Nmea, WritesRmcAndVtgWithTheDateSpeedInKnotsAndCourse) {
  const NmeaFix fix{.t = SimTime::seconds(61261.5), .lat_deg = -33.875, .lon_deg = -151.2, .quality = 1, .speed_mps = 1.0, .course_deg = 90.0};
  EXPECT_EQ(nmeaSentence(NmeaSentence::Rmc, fix), "$GNRMC,010101.50,A,3352.50000,S,15112.00000,W,1.94,90.0,020526,,,A*49\r\n");
  EXPECT_EQ(nmeaSentence(NmeaSentence::Vtg, fix), "$GNVTG,90.0,T,,M,1.94,N,3.60,K,A*23\r\n");
}

TEST(Nmea, MarksAFixWithoutQualityInvalidInRmc) {
  const NmeaFix fix{.lat_deg = 41.9, .lon_deg = 123.4, .quality = 0};
  EXPECT_NE(nmeaSentence(NmeaSentence::Rmc, fix).find(",V,4154.00000,N,"), std::string::npos);
}

std::string readFor(int fd, int ms) {
  std::string got;
  char b[512];
  pollfd p{fd, POLLIN, 0};
  while (::poll(&p, 1, ms) > 0) {
    const ssize_t n = ::read(fd, b, sizeof b);
    if (n <= 0) break;
    got.append(b, static_cast<std::size_t>(n));
  }
  return got;
}

// GNSS_STATUS then GNSS_FIX, as the GNSS publishes them.
std::vector<fwif::CanFrame> gnssFrames(const fwif::Catalogue& cat) {
  std::vector<fwif::CanFrame> f(2);
  cat.encode(fwif::Group::GnssStatus, fwif::views::GnssStatus{.quality = fwif::views::GnssStatus::Quality::Dgps, .satellites = 12, .hdop = 0.8, .height = 50.0}.values(), f[0]);
  cat.encode(fwif::Group::GnssFix, fwif::views::GnssFix{.latitude = 41.9, .longitude = 123.4}.values(), f[1]);
  return f;
}

struct Pty {
  NmeaPort port = NmeaPort::open("pty", 115200);
  int reader = ::open(port.path().c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  ~Pty() { ::close(reader); }
};

plant::Truth movingNorth(double mps) {
  plant::Truth truth;
  truth.chassis.velocity = {0.0, mps};
  return truth;
}

// The writer hears GNSS_STATUS then GNSS_FIX on their way to the firmware and writes GGA and
// VTG; the robot drives north at 0.5 m/s, so the course is 0°. Beside the link, the frames go on.
TEST(NmeaWriter, WritesEachFixSentToTheFirmwareAsItsSentencesOnAPty) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  Pty pty;
  ASSERT_GE(pty.reader, 0) << pty.port.path();
  const faults::Boundaries none;
  NmeaWriter writer(cat, {{NmeaSentence::Gga, NmeaSentence::Vtg}, false, 0.0}, pty.port, none, Rng(1));
  writer.afterStep(SimTime::ms(1500), movingNorth(0.5), {});
  std::vector<fwif::CanFrame> frames = gnssFrames(cat);
  writer.frames(SimTime::ms(1500), frames);
  EXPECT_EQ(frames.size(), 2u);
  const std::string got = readFor(pty.reader, 200);
  EXPECT_EQ(got.find("$GNGGA,080001.50,4154.00000,N,12324.00000,E,2,12,0.8,50.0,M,0.0,M,,*"), 0u) << got;
  EXPECT_NE(got.find("\r\n$GNVTG,0.0,T,,M,0.97,N,1.80,K,D*"), std::string::npos) << got;
  EXPECT_EQ(writer.written(), 2u);
  EXPECT_EQ(writer.dropped(), 0u);
  EXPECT_EQ(writer.damaged(), 0u);
}

TEST(NmeaWriter, NmeaOnlyTakesTheGnssFramesOffTheLinkAndLeavesTheOthers) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  Pty pty;
  const faults::Boundaries none;
  NmeaWriter writer(cat, {{NmeaSentence::Rmc}, true, 0.0}, pty.port, none, Rng(1));
  std::vector<fwif::CanFrame> frames = gnssFrames(cat);
  fwif::CanFrame imu;  // any other frame
  cat.encode(fwif::Group::ImuGyro, fwif::GroupValues{}, imu);
  frames.insert(frames.begin() + 1, imu);
  writer.frames(SimTime::ms(100), frames);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id, imu.id);
  EXPECT_EQ(readFor(pty.reader, 200).find("$GNRMC,080000.10,A,4154.00000,N"), 0u);
  EXPECT_EQ(writer.written(), 1u);
}

// VTG's km/h field, in m/s.
double vtgSpeed(const std::string& sentence) {
  std::size_t at = 0;
  for (int comma = 0; comma < 7; ++comma) at = sentence.find(',', at) + 1;
  return std::stod(sentence.substr(at)) / 3.6;
}

TEST(NmeaWriter, ReportsTheSpeedWithTheReceiversVelocityNoise) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  Pty pty;
  const faults::Boundaries none;
  NmeaWriter writer(cat, {{NmeaSentence::Vtg}, false, 0.05}, pty.port, none, Rng(7));
  writer.afterStep(SimTime::zero(), movingNorth(1.0), {});
  double sum = 0.0, sum2 = 0.0;
  const int n = 1000;
  std::string got;
  for (int i = 0; i < n; ++i) {
    std::vector<fwif::CanFrame> frames = gnssFrames(cat);
    writer.frames(SimTime::ms(100 * i), frames);
    got += readFor(pty.reader, 0);
  }
  got += readFor(pty.reader, 100);
  int read = 0;
  for (std::size_t at = 0; (at = got.find("$GNVTG", at)) != std::string::npos; ++at, ++read) {
    const double e = vtgSpeed(got.substr(at)) - 1.0;  // along the motion the speed error is the north noise
    sum += e;
    sum2 += e * e;
  }
  ASSERT_EQ(read, n);
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sigma, 0.05, 0.006);  // km/h to two decimals: 3 mm/s steps
}

bool validSentence(const std::string& line) {
  if (line.size() < 6 || line[0] != '$' || line.compare(line.size() - 2, 2, "\r\n") != 0) return false;
  const std::size_t star = line.rfind('*');
  if (star == std::string::npos || star + 5 != line.size()) return false;
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", nmeaChecksum(std::string_view(line).substr(1, star - 1)));
  return line.compare(star + 1, 2, hex) == 0;
}

TEST(NmeaWriter, AGnssGarbageWindowDamagesEverySentenceAndNoOtherTime) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  Pty pty;
  faults::FaultDef garbage{.target = faults::Target::Gnss, .mode = faults::Mode::Garbage};
  garbage.schedule.at = SimTime::s(1);
  garbage.schedule.duration = SimTime::s(1);
  faults::FaultInjector injector({garbage}, 3, fwif::CanFrame{});
  faults::Boundaries b;
  injector.attach(b);
  NmeaWriter writer(cat, {{NmeaSentence::Gga, NmeaSentence::Rmc, NmeaSentence::Vtg}, false, 0.05}, pty.port, b, Rng(1));
  int valid_outside = 0, invalid_inside = 0, inside = 0;
  for (int i = 0; i < 30; ++i) {  // 0 .. 2.9 s, a fix every 100 ms
    const SimTime t = SimTime::ms(100 * i);
    b.afterStep(t, movingNorth(0.5), {});
    std::vector<fwif::CanFrame> frames = gnssFrames(cat);
    writer.frames(t, frames);
    const std::string got = readFor(pty.reader, 50);
    std::size_t lines = 0;
    for (std::size_t at = 0, end; (end = got.find("\r\n", at)) != std::string::npos; at = end + 2, ++lines) {
      const bool valid = validSentence(got.substr(at, end + 2 - at));
      const bool in_window = t >= SimTime::s(1) && t < SimTime::s(2);
      inside += in_window ? 1 : 0;
      (in_window ? invalid_inside : valid_outside) += (valid != in_window) ? 1 : 0;
    }
    EXPECT_EQ(lines, 3u) << got;
  }
  EXPECT_EQ(inside, 30);
  EXPECT_EQ(invalid_inside, 30) << "every sentence in the window is damaged";
  EXPECT_EQ(valid_outside, 60) << "none outside it is";
  EXPECT_EQ(writer.damaged(), 30u);
}

TEST(NmeaPort, RefusesADeviceThatIsNotThereNamingIt) {
  try {
    NmeaPort::open("/dev/no-such-gnss", 115200);
    FAIL() << "opened a missing device";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/no-such-gnss"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hil::bench
