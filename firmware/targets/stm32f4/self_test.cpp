// The firmware self-test ELF: the reference firmware core on the real ISA (Cortex-M4F, hard
// float, newlib's libm), run through its lockstep loop for 3 simulated seconds, exact and
// latched, from inputs built here. It checks the reports come at their cycle times, that both
// deliveries give the same frames and that the estimator starts; it prints the control cycle's
// cost in cycles and the stack's high-water mark, and exits QEMU (semihosting) with 0 or 1.
// `qemu-system-arm -M netduinoplus2 -nographic -semihosting-config enable=on,target=native
//  -kernel hil_stm32f4_self_test.elf`

#include <cstdint>
#include <cstring>
#include <new>

#include "firmware/core/firmware.hpp"
#include "firmware/core/lockstep.hpp"
#include "firmware/core/run_loops.hpp"
#include "firmware/targets/stm32f4/board.hpp"
#include "firmware/targets/stm32f4/kernel_timing.hpp"
#include "firmware/targets/stm32f4/semihosting.hpp"

namespace {

// Frames in and out through fixed rings, as a CAN peripheral's mailboxes would hold them.
class RingHal final : public fw::Hal {
 public:
  static constexpr int kSize = 64;
  std::uint64_t micros() override { return stm32::micros(); }
  bool receive(fw::Frame& out) override {
    if (rx_head_ == rx_tail_) return false;
    out = rx_[rx_head_++ % kSize];
    return true;
  }
  bool transmit(const fw::Frame& f) override {
    if (tx_n_ == kSize) return false;
    tx_[tx_n_++] = f;
    return true;
  }
  std::uint32_t cycles() override { return stm32::cycles(); }
  std::uint32_t cyclesPerMicrosecond() override { return stm32::kCoreHz / 1000000; }

  void push(const fw::Frame& f) { rx_[rx_tail_++ % kSize] = f; }
  int sent() const { return tx_n_; }
  const fw::Frame& sentAt(int i) const { return tx_[i]; }
  void clearSent() { tx_n_ = 0; }

 private:
  fw::Frame rx_[kSize], tx_[kSize];
  unsigned rx_head_ = 0, rx_tail_ = 0;
  int tx_n_ = 0;
};

constexpr std::uint64_t kEnd = 3000000, kCycle = 5000;  // µs

// One publish time's inputs: encoders every 1 ms, the gyro 2 ms after each cycle, a GNSS fix
// and a heading 3 ms after every 100 ms, as the bench publishes them.
int inputsAt(std::uint64_t t, const fw::RobotConfig& c, fw::Frame (&out)[4]) {
  int n = 0;
  const auto counts = static_cast<std::int32_t>(t / 1000) * 3;
  out[n++] = fw::msg::pack(fw::msg::Encoders{.left_count = counts, .right_count = counts});
  if (t % 5000 == 2000) out[n++] = fw::msg::pack(fw::msg::ImuGyro{.gyro_z = 0.01f});
  if (t % 100000 == 3000) {
    out[n++] = fw::msg::pack(fw::msg::GnssFix{.latitude_raw = c.nav.origin_lat_e7, .longitude_raw = c.nav.origin_lon_e7});
    out[n++] = fw::msg::pack(fw::msg::ImuHeading{.heading = 0.0f});
  }
  return n;
}

// What one run sent, STEP_DONE, LOOP_TIMING and KERNEL_TIMING left out, folded into a checksum and counted.
struct Outcome {
  std::uint32_t checksum = 2166136261u;
  int frames = 0, wheel = 0, fw_state = 0;
  void add(const fw::Frame& f) {
    // LOOP_TIMING and KERNEL_TIMING carry measured cycle counts, which differ run to run outside -icount.
    if (f.id == fw::msg::StepDone::kId || f.id == fw::msg::LoopTiming::kId || f.id == fw::msg::KernelTiming::kId) return;
    ++frames;
    wheel += f.id == fw::msg::WheelCmd::kId;
    fw_state += f.id == fw::msg::FwState::kId;
    const unsigned char* p = f.data;
    for (unsigned i = 0; i < 8; ++i) checksum = (checksum ^ p[i]) * 16777619u;
    checksum = (checksum ^ f.id) * 16777619u;
  }
};

RingHal g_hal;
fw::Firmware g_fw(fw::RobotConfig{}, g_hal);  // ~24 KB: in .bss, built before main
alignas(fw::Firmware) unsigned char g_second[sizeof(fw::Firmware)];

void drain(Outcome& o) {
  for (int i = 0; i < g_hal.sent(); ++i) o.add(g_hal.sentAt(i));
  g_hal.clearSent();
}

Outcome runExact(fw::Firmware& fw, const fw::RobotConfig& c) {
  fw::LockstepLoop loop(g_hal);
  Outcome o;
  fw::Frame in[4];
  for (std::uint64_t t = 0; t <= kEnd; t += 1000) {
    const int n = inputsAt(t, c, in);
    for (int i = 0; i < n; ++i) g_hal.push(in[i]);
    g_hal.push(fw::msg::pack(fw::msg::Sync{.time_us = t}));
    loop.poll(fw);
    drain(o);
  }
  return o;
}

Outcome runLatched(fw::Firmware& fw, const fw::RobotConfig& c) {
  fw::LockstepLoop loop(g_hal);
  Outcome o;
  fw::Frame in[4];
  for (std::uint64_t cycle = 0; cycle <= kEnd; cycle += kCycle) {
    for (std::uint64_t t = cycle == 0 ? 0 : cycle - kCycle + 1000; t <= cycle; t += 1000) {
      g_hal.push(fw::msg::pack(fw::msg::TimeMark{.time_us = t}));
      const int n = inputsAt(t, c, in);
      for (int i = 0; i < n; ++i) g_hal.push(in[i]);
      loop.poll(fw);  // latched frames are handled as they come: the ring never fills
      drain(o);
    }
    g_hal.push(fw::msg::pack(fw::msg::Sync{.time_us = cycle}));
    loop.poll(fw);
    drain(o);
  }
  return o;
}

bool expect(bool ok, const char* what) {
  stm32::hostWrite(ok ? "  ok   " : "  FAIL ");
  stm32::hostWrite(what);
  stm32::hostWrite("\n");
  return ok;
}

void line(const char* label, unsigned long value, const char* unit) {
  char b[24];
  stm32::hostWrite(label);
  stm32::hostWrite(stm32::decimal(value, b));
  stm32::hostWrite(unit);
}

}  // namespace

int main() {
  stm32::startSysTick();
  const fw::RobotConfig config;
  stm32::hostWrite("hil_stm32f4_self_test: the reference firmware core on the Cortex-M4F\n");
  const Outcome exact = runExact(g_fw, config);
  const std::uint32_t cycles = g_fw.cyclesRun();
  const std::uint64_t busy = g_fw.busyCounts();
  auto* second = new (g_second) fw::Firmware(config, g_hal);  // placement: no heap
  const Outcome latched = runLatched(*second, config);
  bool ok = true;
  ok = expect(exact.wheel == 601, "a WHEEL_CMD every 5 ms cycle (601 in 3 s)") && ok;
  ok = expect(exact.fw_state == 30, "a FW_STATE every 100 ms (30 in 3 s: cycle 3, 23, ... 583)") && ok;
  ok = expect(g_fw.estimator().started() && second->estimator().started(), "the estimator started from GNSS and heading") && ok;
  ok = expect(g_fw.estimator().speed() > 0.1f, "the encoders give a forward speed") && ok;
  ok = expect(latched.frames == exact.frames && latched.checksum == exact.checksum,
              "latched inputs (TIME_MARK) give the frames of exact delivery") && ok;
  line("  control cycle: ", static_cast<unsigned long>(busy / (cycles == 0 ? 1 : cycles)), " counts on average");
  stm32::hostWrite(stm32::cycleSource() == stm32::CycleSource::Dwt ? " (DWT_CYCCNT)\n" : " (SysTick: no DWT cycle counter here)\n");
  line("  stack high-water mark: ", stm32::stackHighWater(), " bytes\n");
  line("  fw::Firmware: ", sizeof(fw::Firmware), " bytes\n");
  const stm32::KernelTimings k = stm32::measureKernels();  // the paper's Table 7
  line("  network evaluation: ", k.network, " cycles\n");
  line("  Kalman step (one axis): ", k.kalman, " cycles\n");
  line("  GA generation (16 balls): ", k.ga_generation, " cycles\n");
  stm32::hostWrite(ok ? "self-test passed\n" : "self-test FAILED\n");
  return ok ? 0 : 1;
}
