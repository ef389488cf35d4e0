#pragma once
// The one YAML reader of hilbench's files: a cursor on a node of a parsed document that reads
// any described struct (config_archive.hpp) at the edge, once. Every problem is a ConfigError
// at "file:line:column" with the key path as data: a YAML syntax error, a key that is not a
// plain name, given twice or unknown (with the known ones), a wrong type, a duration without
// its unit, an unknown name. A key that is absent (or null) keeps the target's value, which is
// how a file extends another: the base is read first, then the extending file over it.
// yaml-cpp stays inside yaml_archive.cpp.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "common/config_archive.hpp"
#include "common/error.hpp"
#include "common/sim_time.hpp"

namespace hil::config {

struct YamlEntry;

// Where each key path was set ("plant.chassis.mass" → file:line:column), across the files of
// one document (a scenario and the bases it extends): a value that reads but fails validate()
// later is reported at its place in the file that set it.
class Marks {
 public:
  void set(const std::string& key_path, Location at) { at_[key_path] = std::move(at); }
  // The place of the longest recorded prefix of `key_path` (unknown when none).
  Location find(const std::string& key_path) const;
  // Runs `validate`; a ConfigError it throws without a place is re-thrown at its key's place,
  // else in `file`.
  template <class F>
  void validate(const std::string& file, F&& validate) const {
    try {
      validate();
    } catch (const ConfigError& e) {
      if (e.where().known()) throw;
      const Location at = find(e.key());
      throw e.at(at.known() ? at : Location{file});
    }
  }

 private:
  std::map<std::string, Location> at_;
};

class YamlArchive {
 public:
  // Parses one document; `marks` (optional) collects where each key was set.
  static YamlArchive parse(const std::string& text, const std::string& file, std::shared_ptr<Marks> marks = nullptr);

  // Reads a described struct from this map: first its keys are checked against the struct's
  // (not a map, a key that is not a plain name, given twice, unknown), then s.describe(*this).
  template <class S>
  void read(S& s) {
    readWith([&](auto& a) { s.describe(a); });
  }
  template <class F>
  void readWith(F&& describe) {
    checkKeysWith(describe);
    describe(*this);
  }
  // Only the check of the keys, for a file that must look at one key before the rest (extends).
  template <class S>
  void checkKeys(S& s) const {
    checkKeysWith([&](auto& a) { s.describe(a); });
  }

  // The describe() vocabulary (config_archive.hpp). Unit and doc are for the key tables.
  bool field(const char* key, double& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, int& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, std::uint32_t& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, std::uint64_t& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, bool& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, std::string& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, SimTime& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, std::chrono::milliseconds& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, Eigen::Vector2d& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, std::vector<std::string>& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, std::vector<std::uint64_t>& v, std::string_view unit, std::string_view doc);
  bool field(const char* key, std::vector<Eigen::Vector2d>& v, std::string_view unit, std::string_view doc);
  template <TextValue T>
  bool field(const char* key, T& v, std::string_view unit, std::string_view doc) {
    std::string text;
    if (!field(key, text, unit, doc)) return false;
    if (const std::string why = T::fromText(text, v); !why.empty()) fail(key, why);
    return true;
  }
  bool degrees(const char* key, double& radians, std::string_view doc);
  bool pair(const char* key, double& x, double& y, std::string_view unit, std::string_view doc);
  template <class E>
  bool choice(const char* key, E& v, std::span<const std::string_view> names, std::string_view) {
    if (!has(key)) return false;
    v = static_cast<E>(nameIndex(key, names));
    return true;
  }
  template <class P, class M>
  bool points(const char* key, std::vector<P>& items, M P::*member, std::string_view unit, std::string_view doc) {
    std::vector<Eigen::Vector2d> xy;
    if (!field(key, xy, unit, doc)) return false;
    items.assign(xy.size(), P{});
    for (std::size_t i = 0; i < xy.size(); ++i) items[i].*member = xy[i];
    return true;
  }
  template <class S>
  bool section(const char* key, S& s, std::string_view doc) {
    return section(key, doc, [&](auto& a) { s.describe(a); });
  }
  // An absent section is read as one without keys, as it always was: its degrees() make their
  // round trip, and its required() keys are not required.
  template <class F>
  bool section(const char* key, std::string_view, F&& describe) {
    at(key).readWith(describe);
    return has(key);
  }
  template <class S>
  bool list(const char* key, std::vector<S>& items, std::string_view) {
    if (!has(key)) return false;
    std::vector<S> read_items;
    for (YamlArchive& item : at(key).items()) item.read(read_items.emplace_back());
    items = std::move(read_items);
    return true;
  }
  template <class F>
  bool custom(const char* key, std::string_view, F&& read_value) {
    if (!has(key)) return false;
    YamlArchive value = at(key);
    read_value(value);
    return true;
  }
  void required(const char* key) const;
  void check(bool ok, const char* key, const std::string& why) const {
    if (!ok) fail(key, why);
  }

  // The node itself, for values of their own shape (custom(), maps keyed by name).
  bool has(const char* key) const;         // given, and not null
  YamlArchive at(const char* key) const;   // the value of `key` (recorded in the marks)
  bool isMap() const;
  bool isList() const;
  std::string scalar(std::string_view expected) const;  // the text of a scalar, else "expected …"
  std::vector<YamlArchive> items() const;               // the elements of a list, else "expected a list"
  // The entries of a map in file order, each key a plain name given once (null: none).
  std::vector<YamlEntry> entries() const;
  std::string flow() const;  // the node as YAML text, in flow style unless the file wrote it as a block

  const std::string& path() const { return path_; }  // "plant.chassis"; "" at the top
  std::string path(const char* key) const;
  const std::string& file() const { return *file_; }
  Location location() const;
  Location location(const char* key) const;  // of the key's value, else of this node
  [[noreturn]] void fail(const std::string& why) const;                  // at this node
  [[noreturn]] void fail(const char* key, const std::string& why) const;  // at the key's value

 private:
  struct Node;
  YamlArchive(std::shared_ptr<const Node> node, std::string path, std::shared_ptr<const std::string> file,
              std::shared_ptr<Marks> marks);

  template <class F>
  void checkKeysWith(F&& describe) const {
    KeyList known;
    describe(known);
    checkKeys(known.keys());
  }
  void checkKeys(const std::vector<std::string>& known) const;
  std::size_t nameIndex(const char* key, std::span<const std::string_view> names);
  template <class T>
  T value(std::string_view expected) const;  // this scalar as a T, else "expected …, got '…'"
  template <class T>
  bool read(const char* key, T& out, std::string_view expected) const;
  void mark(const char* key) const;

  std::shared_ptr<const Node> node_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
  std::shared_ptr<Marks> marks_;
};

struct YamlEntry {
  std::string key;
  Location key_at;  // where the key itself is written
  YamlArchive value;
};

// Parses a duration with its unit ("100 ms", "2 s", "1.5 min", "500 us"); false when it is not one.
bool parseDuration(const std::string& text, SimTime& out);

}  // namespace hil::config
