#include "bench/scenario.hpp"

#include <fstream>
#include <memory>

#include "common/error.hpp"
#include "common/hash.hpp"
#include "common/text_file.hpp"
#include "common/yaml_archive.hpp"

namespace hil::bench {
namespace {

std::string readText(const std::filesystem::path& path) {
  std::optional<std::string> text = readTextFile(path);
  if (!text) throw ConfigError(path.string(), "cannot read the scenario file");
  return std::move(*text);
}

// Reads `text` over `s`: the file it extends first, then its own keys.
void readInto(Scenario& s, const std::string& text, const std::string& file, const std::filesystem::path& dir, int depth,
              const std::shared_ptr<config::Marks>& marks) {
  if (depth > 8) throw ConfigError(Location{file}, "extends", "more than 8 levels of 'extends' (a cycle?)");
  config::YamlArchive root = config::YamlArchive::parse(text, file, marks);
  root.checkKeys(s);
  if (std::string base; root.field("extends", base, "", "")) {
    const std::filesystem::path path = dir / base;
    std::ifstream probe(path);
    if (!probe || !std::filesystem::is_regular_file(path)) root.fail("extends", "cannot read '" + path.string() + "'");
    readInto(s, readText(path), path.string(), path.parent_path(), depth + 1, marks);
  }
  s.files.push_back(file);
  Fnv1a h;
  h.u64(s.hash);
  h.str(text);
  s.hash = h.digest();
  const CatalogueSpec before = s.catalogue;
  root.read(s);
  // A path is relative to the file that sets it, not to whichever file extends that one.
  for (auto [path, old] : {std::pair{&s.catalogue.dbc, &before.dbc}, std::pair{&s.catalogue.signal_map, &before.signal_map}})
    if (*path != *old && !path->empty() && std::filesystem::path(*path).is_relative())
      *path = std::filesystem::absolute(dir / *path).lexically_normal().string();
}

}  // namespace

std::string FirmwareSpec::fromText(const std::string& text, FirmwareSpec& out) {
  if (text == "reference") {
    out.kind = Kind::Reference;
    out.command.clear();
    return "";
  }
  if (text.rfind("exec:", 0) == 0 && text.size() > 5) {
    out.kind = Kind::Exec;
    out.command = text.substr(5);
    return "";
  }
  if (text.rfind("qemu:", 0) == 0 && text.size() > 5) {
    out.kind = Kind::Qemu;
    out.command = text.substr(5);
    return "";
  }
  if (text == "board") {
    out.kind = Kind::Board;
    out.command.clear();
    return "";
  }
  return "expected 'reference', 'exec:PATH [ARGS…]', 'qemu:ELF' or 'board', got '" + text + "'";
}

std::string FirmwareSpec::toText() const {
  switch (kind) {
    case Kind::Reference: return "reference";
    case Kind::Exec: return "exec:" + command;
    case Kind::Qemu: return "qemu:" + command;
    case Kind::Board: return "board";
  }
  return "reference";
}

FirmwareSpec parseFirmwareSpec(const std::string& text) {
  FirmwareSpec f;
  if (const std::string why = FirmwareSpec::fromText(text, f); !why.empty()) throw ConfigError("firmware", why);
  return f;
}

void Scenario::validate() const {
  faults::validate(loop.faults);
  const Validator v("");
  v.check(duration > SimTime::zero(), "duration", "must be > 0");
  v.check(end_after_standby >= SimTime::zero(), "end_after_standby", "must be >= 0");
  v.check(loop.lockstep.step_timeout.count() > 0, "lockstep.step_timeout", "must be at least 1 ms");
  const std::string& link = firmware.link;
  if (firmware.kind == FirmwareSpec::Kind::Board)
    v.check(link.find("://") != std::string::npos, "link", "a board is on a link URL: socketcan://can0, slcan:///dev/ttyACM0, cobs:///dev/ttyUSB0");
  else if (firmware.kind == FirmwareSpec::Kind::Reference)
    v.check(link.empty(), "link", "the in-process reference firmware has no link; a link goes with exec:, qemu: or board");
  else if (firmware.kind == FirmwareSpec::Kind::Qemu)
    v.check(link.empty() || link == "cobs" || link == "slcan", "link", "a qemu firmware's USART speaks cobs (the default) or slcan");
  else
    v.check(link.empty() || link == "unix" || link.rfind("unix?", 0) == 0 || link.find("://") != std::string::npos, "link",
            "expected 'unix', 'unix?spin_us=50' or a link URL such as socketcan://vcan0");
  checks.validate("checks");
  if (checks.get<SafetyCheckDef>().enabled)
    v.check(checks.get<SafetyCheckDef>().settle < end_after_standby, "checks.safety.settle",
            "must be shorter than end_after_standby, or motion after Standby is never checked");
  loop.plant.validate("plant");
  loop.sensors.validate("sensors");
  loop.realtime.validate("realtime");
}

Scenario parseScenario(std::string_view yaml, const std::string& file, const std::filesystem::path& dir) {
  // A scenario is a few KB: a larger file is the wrong one (a log, an image), and YAML would
  // take seconds over it before saying so. An empty one is a file cut short or never written.
  constexpr std::size_t kMaxBytes = 1u << 20;
  if (yaml.size() > kMaxBytes)
    throw ConfigError(Location{file}, "", std::to_string(yaml.size()) + " bytes: no scenario is over 1 MiB (the wrong file?)");
  if (yaml.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw ConfigError(Location{file}, "", "empty: a scenario needs at least one key ('extends: smoke.yaml' runs a shipped one)");
  Scenario s;
  const auto marks = std::make_shared<config::Marks>();
  readInto(s, std::string(yaml), file, dir, 0, marks);
  marks->validate(file, [&] { s.validate(); });  // an impossible value, at its place in the file that set it
  if (s.name.empty()) s.name = std::filesystem::path(file).stem().string();
  return s;
}

Scenario loadScenario(const std::filesystem::path& path) {
  return parseScenario(readText(path), path.string(), path.parent_path());
}

}  // namespace hil::bench
