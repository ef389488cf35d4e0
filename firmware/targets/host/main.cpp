// hil_fw_host: the reference firmware as a normal process on a bench link.
//   hil_fw_host unix:///tmp/bench.sock            lockstep (the bench's SYNC time is its clock)
//   hil_fw_host socketcan://vcan0 --free-running  its own monotonic clock, for real-time benches
//   hil_fw_host slcan:///dev/ttyACM0?baud=921600
//   hil_fw_host unix:///tmp/bench.sock --delivery exact   declare exact delivery (default: latched)
// In lockstep LOOP_TIMING reports 0 µs loops (the firmware runs in zero simulated time) unless
// --host-loop-timing asks for this host's measurements; free-running always measures.
// Exit status: 0 the bench closed the link or SIGTERM/SIGINT arrived; 1 the link failed while
// running; 2 bad usage or a link that cannot be opened (the message names the URL and why).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "firmware/targets/link/linked_firmware.hpp"
#include "firmware_iface/transport.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;  // set by the signal handler only

void onSignal(int) { g_stop = 1; }

void installHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking receive returns at once
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

struct Options {
  bool free_running = false, host_timing = false, verbose = false;
  fw::LockstepLoop::Delivery delivery = fw::LockstepLoop::Delivery::Latched;
};

int run(hil::fwif::Transport& link, const Options& o) {
  using namespace std::chrono;
  const bool free_running = o.free_running;
  const auto clock = free_running || o.host_timing ? hil::fwlink::CycleClock::Host : hil::fwlink::CycleClock::Simulated;
  hil::fwlink::LinkedFirmware fw(link, {}, clock, o.delivery);
  constexpr microseconds kPollTick{100000};  // how often a quiet link checks for SIGTERM
  while (g_stop == 0) {
    hil::fwif::IoStatus status;
    if (free_running) {
      const std::uint32_t next_us = fw.pollFreeRunning();
      if (!fw.hal().waitForFrame(microseconds(next_us < 100000 ? next_us : 100000), status) &&
          status != hil::fwif::IoStatus::Timeout) {
        if (status == hil::fwif::IoStatus::Closed || g_stop != 0) break;
        return 1;
      }
      continue;
    }
    if (!fw.hal().waitForFrame(kPollTick, status)) {
      if (status == hil::fwif::IoStatus::Timeout) continue;
      if (status == hil::fwif::IoStatus::Closed) break;
      if (g_stop != 0) break;  // EINTR from the signal
      std::fprintf(stderr, "hil_fw_host: %s: link failed (errno %d)\n", link.url().c_str(), link.stats().last_errno);
      return 1;
    }
    fw.pollLockstep();
  }
  if (o.verbose)
    std::fprintf(stderr, "hil_fw_host: %s: %u cycles, %u frames, %u unknown, %u bad, %d resets, bench clock %+lld us\n",
                 link.url().c_str(), fw.firmware().cyclesRun(), fw.firmware().counters().frames, fw.firmware().counters().unknown_frames,
                 fw.firmware().counters().bad_frames, fw.resets(), static_cast<long long>(fw.benchClockOffset()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hil_fw_host: the hilbench reference firmware as a host process"};
  std::string url;
  Options o;
  app.add_option("url", url, "link URL: unix:///path, socketcan://vcan0, slcan:///dev/tty...")->required();
  app.add_flag("--free-running", o.free_running, "run on the process's own clock instead of the bench's SYNC");
  app.add_flag("--host-loop-timing", o.host_timing,
               "in lockstep, report loop times measured on this host (frame logs then differ run to run)");
  const std::map<std::string, fw::LockstepLoop::Delivery> deliveries{{"exact", fw::LockstepLoop::Delivery::Exact},
                                                                      {"latched", fw::LockstepLoop::Delivery::Latched}};
  app.add_option("--delivery", o.delivery, "lockstep inputs: latched (handled at their TIME_MARK times) or exact")
      ->transform(CLI::CheckedTransformer(deliveries, CLI::ignore_case));
  app.add_flag("-v,--verbose", o.verbose, "print counters on exit");
  CLI11_PARSE(app, argc, argv);
  installHandlers();
  try {
    auto link = hil::fwif::openTransport(url);
    return run(*link, o);
  } catch (const std::exception& e) {  // ConfigError (bad URL) or TransportError (cannot open)
    std::fprintf(stderr, "hil_fw_host: %s\n", e.what());
    return 2;
  }
}
