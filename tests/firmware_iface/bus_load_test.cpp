#include "firmware_iface/bus_load.hpp"

#include <cstdio>

#include <gtest/gtest.h>

#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/dbc_parser.hpp"

namespace hil::fwif {
namespace {

TEST(BusLoad, WorstCaseFrameLengthsMatchTheStuffingBound) {
  EXPECT_EQ(worstCaseFrameBits(8, false), 135);  // 111 bits unstuffed + 24 stuff bits
  EXPECT_EQ(worstCaseFrameBits(0, false), 55);
  EXPECT_EQ(worstCaseFrameBits(8, true), 160);
}

TEST(BusLoad, RobotCatalogueStaysUnderFortyPercentAtOneMegabit) {
  const Dbc dbc = parseDbc(robotDbcText());
  const BusLoad load = nominalBusLoad(dbc, 1e6);
  for (const MessageLoad& m : load.periodic)
    std::printf("  %-18s %7.1f frames/s × %3d bits = %6.2f %%\n", m.name.c_str(), m.frames_per_s, m.bits_per_frame,
                100.0 * m.frames_per_s * m.bits_per_frame / 1e6);
  std::printf("  periodic total %.2f %% of 1 Mbit/s; event messages not counted:", 100.0 * load.fraction);
  for (const std::string& e : load.event) std::printf(" %s", e.c_str());
  std::printf("\n");
  EXPECT_LT(load.fraction, 0.40);
  EXPECT_EQ(load.event.size(), 3u);  // SYNC, BENCH_CONTROL, STEP_DONE
  // On a real bus in lockstep, add one SYNC and one STEP_DONE per stop; the bench stops at
  // least every 5 ms (the encoders' and the control loop's period).
  const double stops_per_s = 200.0;
  const double lockstep = stops_per_s * (worstCaseFrameBits(dbc.find("SYNC")->dlc, false) +
                                         worstCaseFrameBits(dbc.find("STEP_DONE")->dlc, false));
  std::printf("  with lockstep at %.0f stops/s: %.2f %%\n", stops_per_s, 100.0 * (load.bits_per_s + lockstep) / 1e6);
  EXPECT_LT((load.bits_per_s + lockstep) / 1e6, 0.40);
  // The camera's detections are counted at their burst size.
  for (const MessageLoad& m : load.periodic)
    if (m.name == "CAMERA_DETECTION") {
      EXPECT_NEAR(m.frames_per_s, 16 * 1000.0 / 33, 1e-9);
    }
}

}  // namespace
}  // namespace hil::fwif
