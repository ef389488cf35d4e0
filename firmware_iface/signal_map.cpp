#include "firmware_iface/signal_map.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/error.hpp"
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

struct Located {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& why) const {
    throw ConfigError(file + ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1) +
                          ": " + key,
                      why);
  }
  std::string where(const YAML::Node& n) const { return file + ":" + std::to_string(n.Mark().line + 1); }
};

// "MESSAGE.SIGNAL" → the two names.
bool splitTarget(const std::string& s, SignalBinding& b) {
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return false;
  b.message = s.substr(0, dot);
  b.signal = s.substr(dot + 1);
  return true;
}

SignalBinding parseBinding(const Located& at, const std::string& key, const YAML::Node& v) {
  SignalBinding b;
  b.where = at.where(v);
  if (v.IsScalar()) {
    if (!splitTarget(v.as<std::string>(), b)) at.fail(v, key, "expected MESSAGE.SIGNAL");
    return b;
  }
  if (!v.IsMap()) at.fail(v, key, "expected MESSAGE.SIGNAL or a map with 'signal'");
  for (const auto& kv : v) {
    const std::string k = kv.first.as<std::string>();
    const YAML::Node& x = kv.second;
    try {
      if (k == "signal") {
        if (!splitTarget(x.as<std::string>(), b)) at.fail(x, key + ".signal", "expected MESSAGE.SIGNAL");
      } else if (k == "scale") {
        b.scale = x.as<double>();
        b.explicit_scale = true;
        if (!std::isfinite(b.scale) || b.scale == 0.0) at.fail(x, key + ".scale", "must be finite and non-zero");
      } else if (k == "offset") {
        b.offset = x.as<double>();
      } else if (k == "unit") {
        b.unit = x.as<std::string>();
      } else {
        at.fail(kv.first, key + "." + k, "unknown key (expected signal, scale, offset, unit)");
      }
    } catch (const YAML::BadConversion&) {
      at.fail(x, key + "." + k, "wrong type");
    }
  }
  if (b.message.empty()) at.fail(v, key, "missing 'signal: MESSAGE.SIGNAL'");
  return b;
}

}  // namespace

SignalMap parseSignalMap(std::string_view yaml, const std::string& file) {
  const Located at{file};
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1),
                      e.msg);
  }
  if (!root.IsMap()) at.fail(root, "(top)", "expected a map with 'version' and 'signals'");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != "version" && k != "signals") at.fail(kv.first, k, "unknown key (expected version, signals)");
  }
  if (!root["version"] || root["version"].as<std::string>() != "1")
    at.fail(root, "version", "must be 1");
  const YAML::Node signals = root["signals"];
  if (!signals || !signals.IsMap()) at.fail(root, "signals", "expected a map of bench signal → MESSAGE.SIGNAL");
  SignalMap map;
  for (const auto& kv : signals) {
    const std::string name = kv.first.as<std::string>();
    const std::string key = "signals." + name;
    if (benchSignal(name) == nullptr) at.fail(kv.first, key, "not a bench signal (see docs/signal_map.md)");
    if (map.bindings.count(name) != 0) at.fail(kv.first, key, "bound twice");
    map.bindings[name] = parseBinding(at, key, kv.second);
  }
  return map;
}

SignalMap loadSignalMap(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseSignalMap(ss.str(), path.string());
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
