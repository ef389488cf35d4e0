// hil_link_echo URL: opens a link as its client end and sends every frame it receives straight
// back with the identifier plus --add (default 1); stops after --count frames or when nothing
// arrives for --idle-ms. A peer for tests of other tools' CAN stacks (python-can, candump).

#include <chrono>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "common/error.hpp"
#include "firmware_iface/transport.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hil_link_echo: echo frames back over a link"};
  std::string url;
  int count = 100, idle_ms = 5000;
  unsigned add = 1;
  app.add_option("url", url, "link URL, e.g. slcan:///dev/pts/3?role=device")->required();
  app.add_option("--count", count, "frames to echo before exiting")->capture_default_str();
  app.add_option("--idle-ms", idle_ms, "give up after this long without a frame")->capture_default_str();
  app.add_option("--add", add, "added to each echoed identifier")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    auto link = hil::fwif::openTransport(url);
    int echoed = 0;
    while (echoed < count) {
      const auto r = link->receive(std::chrono::milliseconds(idle_ms));
      if (r.status != hil::fwif::IoStatus::Ok) {
        std::fprintf(stderr, "hil_link_echo: %s after %d frames\n",
                     r.status == hil::fwif::IoStatus::Timeout ? "idle" : "link closed", echoed);
        return 1;
      }
      hil::fwif::CanFrame f = r.frame;
      f.id = (f.id + add) & (f.extended ? 0x1FFFFFFFu : 0x7FFu);
      if (link->send(f) != hil::fwif::IoStatus::Ok) return 1;
      ++echoed;
    }
    std::printf("echoed %d frames; protocol errors %llu\n", echoed,
                static_cast<unsigned long long>(link->stats().protocol_errors));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hil_link_echo: %s\n", e.what());
    return 2;
  }
}
