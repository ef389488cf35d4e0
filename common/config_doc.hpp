#pragma once
// The key tables of a described struct (config_archive.hpp): the archive that walks describe()
// on a default-constructed struct and records every key with its unit, its default and its doc,
// and the Markdown tables made of them (docs/scenario.md's, by tools/hil_config_doc).

#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/config_archive.hpp"
#include "common/sim_time.hpp"

namespace hil::config {

struct KeyDoc {
  std::string key;       // full path: "plant.chassis.mass", "faults[].target"
  std::string unit;      // "" when none
  std::string fallback;  // the default as it would be written, or words ("required", "none")
  std::string doc;
  bool literal = true;   // fallback is a value as written, not words
  bool section = false;  // a sub-map or a list of maps, detailed by the rows under it
};

class DocArchive {
 public:
  explicit DocArchive(std::vector<KeyDoc>& rows, std::string prefix = "") : rows_(&rows), prefix_(std::move(prefix)) {}

  bool field(const char* key, const double& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const int& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const std::uint32_t& v, std::string_view unit, std::string_view doc);  // in hex
  bool field(const char* key, const std::uint64_t& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const bool& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const std::string& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const SimTime& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const std::chrono::milliseconds& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const Eigen::Vector2d& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const std::vector<std::string>& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, const std::vector<std::uint64_t>& v, std::string_view unit, std::string_view doc);
  template <TextValue T>
  bool field(const char* key, const T& v, std::string_view unit, std::string_view doc) {
    return add(key, unit, v.toText(), doc);
  }
  bool degrees(const char* key, const double& radians, std::string_view doc);
  bool pair(const char* key, const double& x, const double& y, std::string_view unit, std::string_view doc);
  template <class E>
  bool choice(const char* key, const E& v, std::span<const std::string_view> names, std::string_view doc) {
    return add(key, "", std::string(names[static_cast<std::size_t>(v)]), doc);
  }
  template <class P, class M>
  bool points(const char* key, const std::vector<P>& items, M P::*, std::string_view unit, std::string_view doc) {
    row(key, unit, items.empty() ? "none" : std::to_string(items.size()) + " points", doc).literal = false;
    return false;
  }
  template <class S>
  bool section(const char* key, S& s, std::string_view doc) {
    return section(key, doc, [&](auto& a) { s.describe(a); });
  }
  template <class F>
  bool section(const char* key, std::string_view doc, F&& describe) {
    row(key, "", "", doc).section = true;
    DocArchive sub(*rows_, path(key));
    describe(sub);
    return false;
  }
  template <class S>
  bool list(const char* key, const std::vector<S>& items, std::string_view doc) {
    KeyDoc& r = row(key, "", items.empty() ? "none" : std::to_string(items.size()) + " items", doc);
    r.section = true;
    r.literal = false;
    S item{};
    DocArchive sub(*rows_, path(key) + "[]");
    item.describe(sub);
    return false;
  }
  template <class F>
  bool custom(const char* key, std::string_view doc, F&&) {
    add(key, "", "", doc);
    return false;
  }
  void required(const char* key);
  void check(bool, const char*, const std::string&) {}

 private:
  std::string path(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  KeyDoc& row(const char* key, std::string_view unit, std::string fallback, std::string_view doc);
  bool add(const char* key, std::string_view unit, std::string fallback, std::string_view doc) {
    row(key, unit, std::move(fallback), doc);
    return false;  // a key table sets nothing
  }

  std::vector<KeyDoc>* rows_;
  std::string prefix_;
};

// A number as a file would give it: the shortest text that reads back to it ("0.4", "200").
std::string numberText(double v);
// A duration with the largest unit that keeps it whole ("100 ms", "2 s").
std::string durationText(SimTime t);

// Markdown tables of `rows`, one per prefix in `tables` ("" for the top level, "plant",
// "faults[]"): each row goes to the table of its longest prefix, its key shown relative to it.
// Each table opens with a heading made of its section's doc.
std::string markdownTables(const std::vector<KeyDoc>& rows, std::span<const std::string> tables);

}  // namespace hil::config
