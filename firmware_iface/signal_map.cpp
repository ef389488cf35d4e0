#include "firmware_iface/signal_map.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/text_file.hpp"
#include "common/yaml_archive.hpp"
#include "firmware_iface/bench_signals.hpp"

namespace hil::fwif {

SignalMap SignalMap::robotDefault() {
  SignalMap m;
  for (const GroupInfo& g : groups())
    for (const BenchSignal& s : g.signals)
      m.bindings[std::string(s.name)] = {std::string(g.dbc_message), std::string(s.dbc_signal), 1.0, false, 0.0,
                                         std::nullopt, "robot.dbc"};
  return m;
}

static const BenchSignal* benchSignal(std::string_view name) {
  for (const GroupInfo& g : groups())
    for (const BenchSignal& s : g.signals)
      if (s.name == name) return &s;
  return nullptr;
}

namespace {

// "MESSAGE.SIGNAL": a signal of the firmware's DBC, as a map names it.
struct DbcSignalName {
  std::string message, signal;

  static std::string fromText(const std::string& s, DbcSignalName& out) {
    const auto dot = s.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return "expected MESSAGE.SIGNAL";
    out = {s.substr(0, dot), s.substr(dot + 1)};
    return "";
  }
  std::string toText() const { return message + "." + signal; }
};

// The keys of a binding's long form (docs/signal_map.md).
struct BindingKeys {
  SignalBinding& b;
  DbcSignalName name;

  template <class A>
  void describe(A& a) {
    a.field("signal", name, "", "MESSAGE.SIGNAL in the firmware's DBC");
    a.required("signal");
    if (a.field("scale", b.scale, "", "DBC value = bench value · scale + offset")) b.explicit_scale = true;
    a.check(b.scale != 0.0, "scale", "must be finite and non-zero");
    a.field("offset", b.offset, "", "added after the scale");
    if (std::string unit; a.field("unit", unit, "", "the DBC side's unit")) b.unit = unit;
  }
};

SignalBinding readBinding(config::YamlArchive& v) {
  SignalBinding b;
  b.where = v.file() + ":" + std::to_string(v.location().line);
  DbcSignalName name;
  if (v.isMap()) {
    BindingKeys keys{b, {}};
    v.read(keys);
    name = keys.name;
  } else if (const std::string why = DbcSignalName::fromText(v.scalar("MESSAGE.SIGNAL or a map with 'signal'"), name);
             !why.empty()) {
    v.fail(why);
  }
  b.message = name.message;
  b.signal = name.signal;
  return b;
}

// The keys of a signal map file.
struct MapKeys {
  std::string version;
  SignalMap map;

  template <class A>
  void describe(A& a) {
    a.field("version", version, "", "1");
    a.custom("signals", "bench signal → MESSAGE.SIGNAL", [&](config::YamlArchive& v) {
      if (!v.isMap()) v.fail("expected a map of bench signal → MESSAGE.SIGNAL");
      for (config::YamlEntry& e : v.entries()) {
        if (benchSignal(e.key) == nullptr) throw ConfigError(e.key_at, e.value.path(), "not a bench signal (see docs/signal_map.md)");
        map.bindings[e.key] = readBinding(e.value);
      }
    });
  }
};

}  // namespace

SignalMap parseSignalMap(std::string_view yaml, const std::string& file) {
  config::YamlArchive root = config::YamlArchive::parse(std::string(yaml), file);
  MapKeys keys;
  root.read(keys);
  root.check(keys.version == "1", "version", "must be 1");
  root.check(root.has("signals"), "signals", "expected a map of bench signal → MESSAGE.SIGNAL");
  return keys.map;
}

SignalMap loadSignalMap(const std::filesystem::path& path) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw ConfigError(path.string(), "cannot open the file");
  return parseSignalMap(*text, path.string());
}

std::optional<double> unitFactor(std::string_view from, std::string_view to) {
  if (from == to) return 1.0;
  struct Pair {
    std::string_view a, b;
    double factor;  // 1 a = factor b
  };
  static constexpr Pair kPairs[] = {
      {"rpm", "rad/s", 0.10471975511965977}, {"m", "mm", 1000.0},     {"m", "cm", 100.0},
      {"rad", "deg", 57.29577951308232},     {"m/s", "mm/s", 1000.0}, {"m/s", "km/h", 3.6},
      {"m/s2", "g", 1.0 / 9.80665},          {"m/s2", "mg", 1000.0 / 9.80665},
      {"rad/s", "deg/s", 57.29577951308232}, {"us", "ms", 1e-3},      {"us", "s", 1e-6},
      {"deg", "rad", 0.017453292519943295},
  };
  for (const Pair& p : kPairs) {
    if (p.a == from && p.b == to) return p.factor;
    if (p.b == from && p.a == to) return 1.0 / p.factor;
  }
  return std::nullopt;
}

}  // namespace hil::fwif
