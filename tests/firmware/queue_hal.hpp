#pragma once
// A HAL over two in-memory queues — what a board's CAN peripheral would hold — for tests and
// fuzz targets that drive the firmware core without a link (tests/firmware, tests/fuzz).

#include <cstdint>
#include <deque>
#include <vector>

#include "firmware/core/hal.hpp"

namespace fw::fakes {

struct QueueHal final : Hal {
  std::deque<Frame> rx;
  std::vector<Frame> tx;
  std::uint32_t clock_ns = 0;
  std::uint64_t now_us = 0;  // the target's own clock (free-running)
  std::uint64_t micros() override { return now_us; }
  bool receive(Frame& out) override {
    if (rx.empty()) return false;
    out = rx.front();
    rx.pop_front();
    return true;
  }
  bool transmit(const Frame& f) override {
    tx.push_back(f);
    return true;
  }
  std::uint32_t cycles() override { return clock_ns += 1500; }  // each read: 1.5 µs later
  std::uint32_t cyclesPerMicrosecond() override { return 1000; }
};

}  // namespace fw::fakes
