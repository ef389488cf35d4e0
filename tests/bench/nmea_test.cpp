// NMEA 0183 output (bench/nmea.hpp, bench/taps/nmea_tap.hpp): sentences with the right fields and
// checksums, and a tap that writes the GNSS frames sent to the firmware onto a pseudo-terminal a
// reader opens by the path the port gives.
#include "bench/nmea.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>

#include "bench/taps/nmea_tap.hpp"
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

// The tap hears GNSS_STATUS then GNSS_FIX on their way to the firmware and writes GGA and VTG;
// the robot drives north at 0.5 m/s, so the course is 0°.
TEST(NmeaTap, WritesEachFixSentToTheFirmwareAsItsSentencesOnAPty) {
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  NmeaPort port = NmeaPort::open("pty", 115200);
  const int reader = ::open(port.path().c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(reader, 0) << port.path();
  NmeaTap tap(cat, {NmeaSentence::Gga, NmeaSentence::Vtg}, port);
  std::vector<fwif::TimedFrame> sent(2);
  sent[0].at = sent[1].at = SimTime::ms(1500);
  cat.encode(fwif::Group::GnssStatus, fwif::views::GnssStatus{.quality = fwif::views::GnssStatus::Quality::Dgps, .satellites = 12, .hdop = 0.8, .height = 50.0}.values(), sent[0].frame);
  cat.encode(fwif::Group::GnssFix, fwif::views::GnssFix{.latitude = 41.9, .longitude = 123.4}.values(), sent[1].frame);
  plant::Truth truth;
  truth.chassis.velocity = {0.0, 0.5};
  FirmwareState state;
  tap.observe({SimTime::ms(1600), truth, {}, {}, sent, {}, {}, state});
  const std::string got = readFor(reader, 200);
  ::close(reader);
  EXPECT_EQ(got.find("$GNGGA,080001.50,4154.00000,N,12324.00000,E,2,12,0.8,50.0,M,0.0,M,,*"), 0u) << got;
  EXPECT_NE(got.find("\r\n$GNVTG,0.0,T,,M,0.97,N,1.80,K,D*"), std::string::npos) << got;
  EXPECT_EQ(tap.written(), 2u);
  EXPECT_EQ(tap.dropped(), 0u);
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
