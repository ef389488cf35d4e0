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
  EXPECT_EQ(load.event.size(), 5u);  // SYNC, BENCH_CONTROL, TIME_MARK, STEP_DONE, LOCKSTEP_MODE
  // On a real bus in lockstep, add one SYNC and one STEP_DONE per stop: exact delivery stops at
  // every publish time (410 per simulated second in paper_16_balls.yaml), latched at the 5 ms
  // cycle with about two TIME_MARKs per stop (docs/lockstep.md).
  const double step = worstCaseFrameBits(dbc.find("SYNC")->dlc, false) + worstCaseFrameBits(dbc.find("STEP_DONE")->dlc, false);
  const double exact = 410.0 * step;
  const double latched = 200.0 * (step + 2.05 * worstCaseFrameBits(dbc.find("TIME_MARK")->dlc, false));
  std::printf("  with lockstep: exact %.2f %%, latched %.2f %%\n", 100.0 * (load.bits_per_s + exact) / 1e6,
              100.0 * (load.bits_per_s + latched) / 1e6);
  EXPECT_LT((load.bits_per_s + exact) / 1e6, 0.40);
  EXPECT_LT(latched, exact);
  // The camera's detections are counted at their burst size.
  for (const MessageLoad& m : load.periodic)
    if (m.name == "CAMERA_DETECTION") {
      EXPECT_NEAR(m.frames_per_s, 16 * 1000.0 / 33, 1e-9);
    }
}

}  // namespace
}  // namespace hil::fwif
