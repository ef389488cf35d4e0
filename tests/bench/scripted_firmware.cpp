// hil_scripted_firmware: a deliberately simple firmware for the bench's own tests. It answers
// each SYNC with STEP_DONE, sends a wheel command every 5 ms of simulated time, and misbehaves
// on request: --hang-after N (stops answering after N SYNCs, staying connected), --exit-after N
// (exits after N SYNCs), --garbage (adds frames of unknown ids and wrong lengths each step),
// --wrong-time-after N (from its Nth SYNC on, its STEP_DONE names a time 1 ms off),
// --bad-datagrams (each step also writes a 3-byte and a 200-byte datagram, no frame's size, on
// a unix:// link's socket).
// Delivery: --latched declares latched delivery; --wake-us N asks to wake every N µs (0: never,
// only on input); --react answers every SYNC that brought inputs with a wheel command at once,
// as an event-driven firmware would (one that then cannot take its inputs latched).
#include <sys/socket.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "firmware/core/lockstep.hpp"
#include "firmware/targets/link/link_hal.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/transport.hpp"

namespace {

fw::Frame latchedDeclaration() { return fw::msg::pack(fw::msg::LockstepMode{.delivery = fw::msg::LockstepMode::Delivery::Latched}); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hil_scripted_firmware"};
  std::string url;
  int hang_after = -1, exit_after = -1, wrong_time_after = -1;
  bool garbage = false, latched = false, react = false, bad_datagrams = false;
  std::uint64_t wake_us = 5000;
  app.add_option("url", url)->required();
  app.add_flag("--latched", latched);
  app.add_option("--wake-us", wake_us);
  app.add_flag("--react", react);
  app.add_option("--hang-after", hang_after);
  app.add_option("--exit-after", exit_after);
  app.add_flag("--garbage", garbage);
  app.add_option("--wrong-time-after", wrong_time_after);
  app.add_flag("--bad-datagrams", bad_datagrams);
  CLI11_PARSE(app, argc, argv);
  try {
    auto link = hil::fwif::openTransport(url);
    const hil::fwif::Catalogue cat = hil::fwif::Catalogue::robot();
    int syncs = 0, inputs = 0;
    std::uint64_t next_command = 0;
    for (;;) {
      const hil::fwif::Received r = link->receive(std::chrono::seconds(10));
      if (r.status != hil::fwif::IoStatus::Ok) return 0;
      std::uint64_t t = 0;
      if (!fw::parseSync(hil::fwlink::toFirmware(r.frame), t)) {
        ++inputs;
        continue;
      }
      ++syncs;
      if (syncs == exit_after) return 0;
      if (syncs == hang_after) std::this_thread::sleep_for(std::chrono::seconds(30));
      if (syncs == 1 && latched)
        link->send(hil::fwlink::fromFirmware(latchedDeclaration()));
      const bool due = wake_us > 0 && t >= next_command;
      if (due || (react && inputs > 0)) {
        hil::fwif::CanFrame cmd;
        cat.encode(hil::fwif::Group::WheelCmd, {10.0, 10.0, static_cast<double>(syncs % 256)}, cmd);
        link->send(cmd);
      }
      if (due) next_command = t + wake_us;
      inputs = 0;
      if (garbage) {
        hil::fwif::CanFrame junk;
        junk.id = 0x7A0;
        junk.len = 8;
        link->send(junk);
        hil::fwif::CanFrame short_cmd;
        cat.encode(hil::fwif::Group::WheelCmd, {1.0, 1.0, 0.0}, short_cmd);
        short_cmd.len = 2;
        link->send(short_cmd);
      }
      if (bad_datagrams && link->readableFd() >= 0) {
        const std::string junk(200, '\x55');
        ::send(link->readableFd(), junk.data(), 3, MSG_NOSIGNAL);
        ::send(link->readableFd(), junk.data(), junk.size(), MSG_NOSIGNAL);
      }
      const std::uint64_t answered = wrong_time_after >= 0 && syncs >= wrong_time_after ? t + 1000 : t;
      link->send(hil::fwlink::fromFirmware(wake_us == 0 ? fw::makeStepDoneWaitingForInput(answered)
                                                        : fw::makeStepDone(answered, next_command - t)));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hil_scripted_firmware: %s\n", e.what());
    return 2;
  }
}
