#pragma once
// Definition structs that describe themselves. A struct read from a configuration file lists its
// keys once, in a member template, and every archive — the YAML reader (yaml_archive.hpp), the
// key-table generator (config_doc.hpp), the key lister below — walks that one list:
//
//   template <class A> void describe(A& a) {
//     a.field("mass", mass, "kg", "chassis mass");           // the key, the member, unit, doc
//     a.degrees("heading_deg", heading, "start heading");   // stored in rad, written in degrees
//     a.section("motor", motor, "the wheel motors");        // a sub-map, itself described
//     a.list("obstacles", obstacles, "static obstacles");   // a list of described maps
//   }
//
// The vocabulary every archive offers (each returns whether the file set the key; only a reader
// ever says true, so `if (a.field(...)) kind = …;` states what a key's presence implies):
//   field(key, T& value, unit, doc)      T: double, int, std::uint32_t, std::uint64_t, bool,
//                                        std::string, SimTime ("100 ms"), std::chrono::milliseconds
//                                        (a duration), Eigen::Vector2d ([x, y]), a list of
//                                        std::string, std::uint64_t or Eigen::Vector2d, or a
//                                        TextValue (below)
//   degrees(key, radians, doc)           a double in rad, written in degrees
//   pair(key, x, y, unit, doc)           two doubles written as one [x, y]
//   choice(key, E& e, names, doc)        an enum written by name; names[i] is the name of E(i)
//   points(key, items, &P::member, unit, doc)   a list of [x, y] into one member of each item
//   section(key, S& s, doc) / section(key, doc, fn)   a sub-map: s.describe(a) or fn(a)
//   list(key, std::vector<S>& items, doc)         a list of maps; given, it replaces the items
//   custom(key, doc, fn)                 a value of its own shape: fn reads it (readers only)
//   required(key)                        the key must be given
//   check(ok, key, why)                  a rule on which keys were given (readers only)
// Plain seconds are a double with unit "s"; a duration with its unit is a SimTime. Ranges stay
// in each struct's validate(): it also guards structs built in code, and its rules span fields.
// This header includes no YAML: plant and sensor headers need none to describe themselves.

#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hil::config {

// A value written as one string with its own syntax ("exec:PROGRAM ARGS"): `fromText` returns
// the reason the text is wrong ("" when it parsed into `out`), `toText` writes the value back.
template <class T>
concept TextValue = requires(T& t, const T& c, const std::string& s) {
  { T::fromText(s, t) } -> std::same_as<std::string>;
  { c.toText() } -> std::same_as<std::string>;
};

// The archive that only lists the keys of a map, in order: what the reader checks a map's keys
// against before reading it (an unknown key or a duplicate is reported before any value).
class KeyList {
 public:
  template <class T>
  bool field(const char* key, T&, std::string_view, std::string_view) { return add(key); }
  bool degrees(const char* key, double&, std::string_view) { return add(key); }
  bool pair(const char* key, double&, double&, std::string_view, std::string_view) { return add(key); }
  template <class E>
  bool choice(const char* key, E&, std::span<const std::string_view>, std::string_view) { return add(key); }
  template <class P, class M>
  bool points(const char* key, std::vector<P>&, M P::*, std::string_view, std::string_view) { return add(key); }
  template <class S>
  bool section(const char* key, S&, std::string_view) { return add(key); }
  template <class F>
  bool section(const char* key, std::string_view, F&&) { return add(key); }
  template <class S>
  bool list(const char* key, std::vector<S>&, std::string_view) { return add(key); }
  template <class F>
  bool custom(const char* key, std::string_view, F&&) { return add(key); }
  void required(const char*) {}
  void check(bool, const char*, const std::string&) {}

  const std::vector<std::string>& keys() const { return keys_; }

 private:
  bool add(const char* key) {
    keys_.emplace_back(key);
    return false;
  }
  std::vector<std::string> keys_;
};

}  // namespace hil::config
