#include "bench/catalogue_spec.hpp"

#include "common/error.hpp"
#include "common/hash.hpp"
#include "common/text_file.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/robot_dbc.hpp"
#include "firmware_iface/signal_map.hpp"

namespace hil::bench {
namespace {

std::string readOrThrow(const std::string& path, const char* key) {
  std::optional<std::string> text = readTextFile(path);
  if (!text) throw ConfigError(std::string("catalogue.") + key, "cannot read '" + path + "'");
  return std::move(*text);
}

}  // namespace

LoadedCatalogue loadCatalogue(const CatalogueSpec& spec) {
  const std::string dbc_text = spec.dbc.empty() ? std::string(fwif::robotDbcText()) : readOrThrow(spec.dbc, "dbc");
  const std::string dbc_name = spec.dbc.empty() ? "robot.dbc (built in)" : spec.dbc;
  fwif::DbcOptions options;
  options.strict = spec.strict;
  fwif::Dbc dbc;
  try {
    dbc = fwif::parseDbc(dbc_text, spec.dbc.empty() ? "robot.dbc" : spec.dbc, options);
  } catch (const fwif::DbcError& e) {
    throw ConfigError("catalogue.dbc", e.what());
  }
  std::vector<std::string> warnings;
  for (const fwif::DbcWarning& w : dbc.warnings)
    warnings.push_back(dbc.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": " + w.tolerance + ": " + w.reason);
  Fnv1a h;
  h.str(dbc_text);
  std::string map_name = "robot.dbc's default map";
  fwif::SignalMap map = fwif::SignalMap::robotDefault();
  if (!spec.signal_map.empty()) {
    const std::string map_text = readOrThrow(spec.signal_map, "signal_map");
    h.str(map_text);
    map = fwif::parseSignalMap(map_text, spec.signal_map);  // throws ConfigError with the file's place
    map_name = spec.signal_map;
  }
  return {fwif::Catalogue(std::move(dbc), map), dbc_name, map_name, h.digest(), std::move(warnings)};
}

}  // namespace hil::bench
