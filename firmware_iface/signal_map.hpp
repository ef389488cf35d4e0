#pragma once
// Binds the bench's signals (bench_signals.hpp) to a firmware's own DBC: which message and
// signal carries each, and how its value converts. Written as YAML by whoever brings the
// firmware (format in docs/signal_map.md); hilbench's own catalogue uses robotDefault().

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace hil::fwif {

struct SignalBinding {
  std::string message;          // DBC message name
  std::string signal;           // DBC signal name
  double scale = 1.0;           // dbc value = bench value · scale + offset
  bool explicit_scale = false;  // the map gave scale: (then differing units are the map's business)
  double offset = 0.0;
  std::optional<std::string> unit;  // the DBC side's unit, converted from the bench's canonical one
  std::string where;            // "file:line" of the binding, for error messages
};

struct SignalMap {
  std::map<std::string, SignalBinding> bindings;  // by bench signal name

  // Every bench signal bound to its namesake in robot.dbc.
  static SignalMap robotDefault();
};

// Throws ConfigError naming file:line and the key for unknown bench signals, malformed entries.
SignalMap parseSignalMap(std::string_view yaml, const std::string& file = "<map>");
SignalMap loadSignalMap(const std::filesystem::path& path);

// Factor from a value in `from` units to `to` units (both as DBC unit strings, e.g. "rpm",
// "rad/s", "mm", "deg"); nullopt when hilbench does not know the pair.
std::optional<double> unitFactor(std::string_view from, std::string_view to);

}  // namespace hil::fwif
