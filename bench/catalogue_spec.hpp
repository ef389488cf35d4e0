#pragma once
// Which catalogue a run speaks: the firmware's own DBC and signal map (`catalogue:` in a
// scenario), or the built-in robot.dbc with its default map. Real-world DBC files are read
// leniently; every irregularity tolerated is kept as a warning for the run report, and
// `strict: true` makes each one an error instead (docs/dbc.md lists the tolerances).

#include <cstdint>
#include <string>
#include <vector>

#include "firmware_iface/catalogue.hpp"

namespace hil::bench {

struct CatalogueSpec {
  std::string dbc;         // path (relative to the scenario file that sets it); empty: the built-in robot.dbc
  std::string signal_map;  // path, likewise; empty: the default map of robot.dbc
  bool strict = false;     // every tolerated DBC irregularity is an error

  template <class A>
  void describe(A& a) {
    a.field("dbc", dbc, "", "the firmware's DBC file (relative to the scenario file); empty: the built-in robot.dbc");
    a.field("signal_map", signal_map, "", "its signal map (YAML, docs/signal_map.md); empty: robot.dbc's default map");
    a.field("strict", strict, "", "true: every irregularity the DBC reader would tolerate is an error");
  }
};

struct LoadedCatalogue {
  fwif::Catalogue catalogue;
  std::string dbc, signal_map;        // what was read, in words ("robot.dbc (built in)" or the path)
  std::uint64_t hash = 0;             // FNV-1a of the DBC text, then the map's
  std::vector<std::string> warnings;  // "file:line:column: tolerance: reason", in file order
};

// Throws ConfigError (key catalogue.dbc or catalogue.signal_map) for an unreadable or invalid
// file, or a map that does not fit the DBC.
LoadedCatalogue loadCatalogue(const CatalogueSpec& spec);

}  // namespace hil::bench
