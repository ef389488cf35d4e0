#pragma once
// A scenario: everything one bench run needs — the world, the robot, its sensors, the firmware
// under test and its link, how long to run, the seed, and the checks with their budgets. Loaded
// from YAML (docs/scenario.md, whose key tables tools/hil_config_doc makes from the describe()
// lists); `extends: base.yaml` reads another file first and this one over it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bench/catalogue_spec.hpp"
#include "bench/checks/check_list.hpp"
#include "bench/closed_loop.hpp"

namespace hil::bench {

struct FirmwareSpec {
  enum class Kind : std::uint8_t { Reference, Exec, Qemu, Board };  // Board: no program, only its link (real time)
  Kind kind = Kind::Reference;  // the in-process reference firmware (inproc://)
  std::string command;          // Exec: a command line; "{link}" becomes the link URL (else it is appended). Qemu: the ELF
  std::string link;             // "": the kind's own. Exec: "unix" (a socket the bench creates, the default) or a
                                // full link URL. Qemu: the USART's framing, "cobs" (the default) or "slcan"

  // "reference", "exec:PROGRAM ARGS…" (the link is a key of its own), "qemu:ELF" (an STM32F4
  // image under QEMU's netduinoplus2, frames on its USART1) or "board" (a device already
  // running on the link URL: socketcan://can0, slcan:///dev/ttyACM0, cobs:///dev/ttyUSB0): the
  // reason the text is not one ("" when it is), and back.
  static std::string fromText(const std::string& text, FirmwareSpec& out);
  std::string toText() const;
};

struct Scenario {
  std::string name;
  std::string description;
  SimTime duration = SimTime::s(300);  // simulated; the run ends earlier once the firmware stands by
  SimTime end_after_standby = SimTime::s(3);  // how long to watch a robot that reports Standby
  ClosedLoopDef loop;                  // plant, sensors, lockstep, faults and the run's one seed
  FirmwareSpec firmware;
  CatalogueSpec catalogue;             // the firmware's DBC and signal map (default: the built-in robot.dbc)
  ChecksDef checks;
  std::vector<std::string> files;      // the files read, base first
  std::uint64_t hash = 0;              // FNV-1a of their texts, in order

  void validate() const;  // throws ConfigError

  // The keys of a scenario file (common/config_archive.hpp).
  template <class A>
  void describe(A& a) {
    a.field("name", name, "", "default: the file's name");
    a.field("description", description, "", "what it is for");
    std::string base;  // read before the rest, by loadScenario; listed so that it is a key
    a.field("extends", base, "", "a scenario read first (relative to this file), this one over it");
    a.field("seed", loop.seed, "", "every random stream of the run derives from it");
    a.field("duration", duration, "", "simulated; the run also ends end_after_standby after Standby");
    a.field("end_after_standby", end_after_standby, "", "how long to watch a robot that reports Standby");
    a.field("firmware", firmware, "",
            "reference (in-process), exec:PROGRAM ARGS ({link}: the link's URL), qemu:ELF (STM32F4 under QEMU) or board (a device on `link`, real time)");
    a.field("link", firmware.link, "",
            "exec: unix (default), unix?spin_us=50 (both ends spin), socketcan://vcan0, slcan://pty or cobs://pty (a serial line, the program opens its slave); qemu: the USART's framing, cobs (default) or slcan");
    a.section("catalogue", catalogue, "the firmware's messages: its DBC and signal map");
    a.choice("timing", loop.timing, timingNames(),
             "lockstep (the bench owns time: SYNC/STEP_DONE) or realtime (wall-clock deadlines, for a board or a free-running firmware)");
    a.section("realtime", loop.realtime, "the bench's own timing in a realtime run");
    a.section("lockstep", "the lockstep protocol", [&](auto& l) {
      l.field("step_timeout", loop.lockstep.step_timeout, "", "wall-clock wait for STEP_DONE before the verdict is hang");
      l.choice("delivery", loop.lockstep.delivery, fwif::deliveryNames(),
               "declared (as the firmware's LOCKSTEP_MODE says; exact if it says nothing), or exact or latched to force one");
    });
    a.section("plant", loop.plant, "the world and the robot");
    a.section("sensors", loop.sensors, "the robot's sensors");
    a.section("checks", checks, "the checks and their budgets");
    a.list("faults", loop.faults, "faults to inject");
  }
};

Scenario loadScenario(const std::filesystem::path& path);
// From text (tests); `file` names it in errors, relative `extends` resolve against `dir`.
Scenario parseScenario(std::string_view yaml, const std::string& file, const std::filesystem::path& dir = ".");

// "exec:PATH ARGS…" or "reference" → a firmware spec; throws ConfigError.
FirmwareSpec parseFirmwareSpec(const std::string& text);

}  // namespace hil::bench
