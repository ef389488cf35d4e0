#pragma once
// A scenario: everything one bench run needs — the world, the robot, its sensors, the firmware
// under test and its link, how long to run, the seed, and the checks with their budgets. Loaded
// from YAML (docs/scenario.md); `extends: base.yaml` reads another file first and this one over it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bench/checks/check_defs.hpp"
#include "bench/closed_loop.hpp"

namespace hil::bench {

struct FirmwareSpec {
  enum class Kind : std::uint8_t { Reference, Exec };
  Kind kind = Kind::Reference;  // the in-process reference firmware (inproc://)
  std::string command;          // Exec: a command line; "{link}" becomes the link URL (else it is appended)
  std::string link = "unix";    // Exec: "unix" (a socket the bench creates) or a full link URL
};

struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  SimTime duration = SimTime::s(300);  // simulated; the run ends earlier once the firmware stands by
  SimTime end_after_standby = SimTime::s(3);  // how long to watch a robot that reports Standby
  ClosedLoopDef loop;                  // plant, sensors, lockstep
  FirmwareSpec firmware;
  ChecksDef checks;
  std::vector<std::string> files;      // the files read, base first
  std::uint64_t hash = 0;              // FNV-1a of their texts, in order

  void validate() const;  // throws ConfigError
};

Scenario loadScenario(const std::filesystem::path& path);
// From text (tests); `file` names it in errors, relative `extends` resolve against `dir`.
Scenario parseScenario(std::string_view yaml, const std::string& file, const std::filesystem::path& dir = ".");

// "exec:PATH ARGS…" or "reference" → a firmware spec; throws ConfigError.
FirmwareSpec parseFirmwareSpec(const std::string& text);

}  // namespace hil::bench
