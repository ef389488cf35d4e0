// hil_scripted_firmware: a deliberately simple firmware for the bench's own tests. It answers
// each SYNC with STEP_DONE and sends a wheel command every 5 ms of simulated time. On request it
// misbehaves, from its Nth SYNC on (options taking N) or throughout:
//   --hang-after N        stops answering, staying connected
//   --exit-after N        exits (status 0); --segfault-after N / --abort-after N die by signal
//   --flood-after N       sends wheel commands as fast as the link takes them, never answering
//   --wrong-time-after N  its STEP_DONE names a time 1 ms off
//   --stale-after N       its STEP_DONE names the previous SYNC's time (out of order)
//   --quiet-after N       sends no more wheel commands, still answering every SYNC
//   --wheels-max          its wheel commands are the signal's extremes (±3276.7 rpm, in turn)
//   --garbage             adds a frame of an unknown id and a short wheel command each step
//   --every-wrong-length  adds the wheel command at each length but its own (0–8) each step
//   --bad-datagrams       each step also writes a 3-byte and a 200-byte datagram, no frame's
//                         size, on a unix:// link's socket
//   --reconnect-after N   closes its link and connects again to the same URL
//   --fork-holder         forks a child at start that sleeps 60 s holding the link open
//   --fork-escapee        the same, and the child leaves the process group (setsid)
//   --ignore-sigterm      ignores SIGTERM (the bench must then SIGKILL it)
//   --chatter             prints 1 MiB to stdout at every SYNC
// Delivery: --latched declares latched delivery; --wake-us N asks to wake every N µs (0: never,
// only on input); --react answers every SYNC that brought inputs with a wheel command at once,
// as an event-driven firmware would (one that then cannot take its inputs latched).
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "firmware/core/lockstep.hpp"
#include "firmware/targets/link/link_hal.hpp"
#include "firmware_iface/catalogue.hpp"
#include "firmware_iface/transport.hpp"

namespace {

using hil::fwif::CanFrame;
using hil::fwif::Group;

fw::Frame latchedDeclaration() { return fw::msg::pack(fw::msg::LockstepMode{.delivery = fw::msg::LockstepMode::Delivery::Latched}); }

struct Script {
  int hang_after = -1, exit_after = -1, segfault_after = -1, abort_after = -1, flood_after = -1;
  int wrong_time_after = -1, stale_after = -1, quiet_after = -1, reconnect_after = -1;
  bool garbage = false, every_wrong_length = false, bad_datagrams = false, wheels_max = false;
  bool latched = false, react = false, fork_holder = false, fork_escapee = false, ignore_sigterm = false;
  bool chatter = false;
  std::uint64_t wake_us = 5000;

  static bool from(int n, int syncs) { return n >= 0 && syncs >= n; }
};

void addOptions(CLI::App& app, Script& s) {
  app.add_flag("--latched", s.latched);
  app.add_option("--wake-us", s.wake_us);
  app.add_flag("--react", s.react);
  app.add_option("--hang-after", s.hang_after);
  app.add_option("--exit-after", s.exit_after);
  app.add_option("--segfault-after", s.segfault_after);
  app.add_option("--abort-after", s.abort_after);
  app.add_option("--flood-after", s.flood_after);
  app.add_option("--wrong-time-after", s.wrong_time_after);
  app.add_option("--stale-after", s.stale_after);
  app.add_option("--quiet-after", s.quiet_after);
  app.add_option("--reconnect-after", s.reconnect_after);
  app.add_flag("--garbage", s.garbage);
  app.add_flag("--every-wrong-length", s.every_wrong_length);
  app.add_flag("--bad-datagrams", s.bad_datagrams);
  app.add_flag("--wheels-max", s.wheels_max);
  app.add_flag("--fork-holder", s.fork_holder);
  app.add_flag("--fork-escapee", s.fork_escapee);
  app.add_flag("--ignore-sigterm", s.ignore_sigterm);
  app.add_flag("--chatter", s.chatter);
}

// The firmware's deaths, from its Nth SYNC.
void dieIfDue(const Script& s, int syncs) {
  if (syncs == s.exit_after) std::exit(0);
  if (syncs == s.abort_after) std::abort();
  if (syncs == s.segfault_after) {  // the default action even where a sanitizer catches SIGSEGV
    ::signal(SIGSEGV, SIG_DFL);
    ::raise(SIGSEGV);
  }
  if (syncs == s.hang_after) std::this_thread::sleep_for(std::chrono::seconds(30));
}

void sendExtras(const Script& s, const hil::fwif::Catalogue& cat, hil::fwif::Transport& link) {
  if (s.garbage) {
    CanFrame junk;
    junk.id = 0x7A0;
    junk.len = 8;
    link.send(junk);
    CanFrame short_cmd;
    cat.encode(Group::WheelCmd, {1.0, 1.0, 0.0}, short_cmd);
    short_cmd.len = 2;
    link.send(short_cmd);
  }
  if (s.every_wrong_length) {
    CanFrame cmd;
    cat.encode(Group::WheelCmd, {1.0, 1.0, 0.0}, cmd);
    const std::uint8_t own = cmd.len;
    for (std::uint8_t len = 0; len <= 8; ++len)
      if (len != own) {
        cmd.len = len;
        link.send(cmd);
      }
  }
  if (s.bad_datagrams && link.readableFd() >= 0) {
    const std::string junk(200, '\x55');
    ::send(link.readableFd(), junk.data(), 3, MSG_NOSIGNAL);
    ::send(link.readableFd(), junk.data(), junk.size(), MSG_NOSIGNAL);
  }
}

int run(const Script& s, const std::string& url) {
  auto link = hil::fwif::openTransport(url);
  if ((s.fork_holder || s.fork_escapee) && ::fork() == 0) {  // the child keeps its copy of the link's descriptor
    if (s.fork_escapee) ::setsid();
    std::this_thread::sleep_for(std::chrono::seconds(60));
    std::_Exit(0);
  }
  const hil::fwif::Catalogue cat = hil::fwif::Catalogue::robot();
  int syncs = 0, inputs = 0;
  std::uint64_t next_command = 0, previous_t = 0;
  for (;;) {
    const hil::fwif::Received r = link->receive(std::chrono::seconds(10));
    if (r.status != hil::fwif::IoStatus::Ok) return 0;
    std::uint64_t t = 0;
    if (!fw::parseSync(hil::fwlink::toFirmware(r.frame), t)) {
      ++inputs;
      continue;
    }
    ++syncs;
    dieIfDue(s, syncs);
    if (s.chatter) {
      static const std::string line(1 << 20, 'x');
      std::fwrite(line.data(), 1, line.size(), stdout);  // fails with EFBIG past the bench's limit
      std::fflush(stdout);
    }
    if (syncs == s.reconnect_after) {
      link.reset();
      link = hil::fwif::openTransport(url);
    }
    if (syncs == 1 && s.latched) link->send(hil::fwlink::fromFirmware(latchedDeclaration()));
    const bool due = s.wake_us > 0 && t >= next_command;
    if ((due || (s.react && inputs > 0)) && !Script::from(s.quiet_after, syncs)) {
      const double rpm = s.wheels_max ? (syncs % 2 ? 1e9 : -1e9) : 10.0;  // saturates at the signal's range
      CanFrame cmd;
      cat.encode(Group::WheelCmd, {rpm, rpm, static_cast<double>(syncs % 256)}, cmd);
      link->send(cmd);
    }
    while (Script::from(s.flood_after, syncs)) {
      CanFrame cmd;
      cat.encode(Group::WheelCmd, {10.0, 10.0, 0.0}, cmd);
      if (link->send(cmd) == hil::fwif::IoStatus::Closed) return 0;
    }
    if (due) next_command = t + s.wake_us;
    inputs = 0;
    sendExtras(s, cat, *link);
    std::uint64_t answered = t;
    if (Script::from(s.wrong_time_after, syncs)) answered = t + 1000;
    if (Script::from(s.stale_after, syncs)) answered = previous_t;
    previous_t = t;
    link->send(hil::fwlink::fromFirmware(s.wake_us == 0 ? fw::makeStepDoneWaitingForInput(answered)
                                                        : fw::makeStepDone(answered, next_command - t)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hil_scripted_firmware"};
  std::string url;
  Script script;
  app.add_option("url", url)->required();
  addOptions(app, script);
  CLI11_PARSE(app, argc, argv);
  if (script.ignore_sigterm) ::signal(SIGTERM, SIG_IGN);
  try {
    return run(script, url);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hil_scripted_firmware: %s\n", e.what());
    return 2;
  }
}
