#pragma once
// Typed reading of a YAML mapping at the edge, once, into definition structs. Every problem is a
// ConfigError "file:line:column: key.path: reason": a wrong type, an impossible shape, a duration
// without its unit, or a key the section does not know (with the keys it does). A key that is
// absent leaves the target's default, which is how a scenario extends another: the base file is
// read first, then the extending file over it.

#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "common/sim_time.hpp"

namespace hil::bench {

class YamlMap {
 public:
  // Where each key path was last set ("plant.chassis.mass" → "file.yaml:12:11"): a value that
  // parses but fails validation later is reported at its place in the file that set it.
  using Marks = std::map<std::string, std::string>;

  // `node` must be a map (or null: an empty section). `path` is its key path ("" at the root).
  YamlMap(const YAML::Node& node, std::string path, std::shared_ptr<const std::string> file,
          std::shared_ptr<Marks> marks = nullptr);

  // Throws for any key not in `known`.
  void allow(std::initializer_list<const char*> known) const;
  bool has(const char* key) const { return get(key).IsDefined() && !get(key).IsNull(); }

  void read(const char* key, double& out) const;
  void read(const char* key, int& out) const;
  void read(const char* key, std::uint64_t& out) const;
  void read(const char* key, bool& out) const;
  void read(const char* key, std::string& out) const;
  void read(const char* key, SimTime& out) const;          // "100 ms", "2 s", "1.5 min", "500 us"
  void read(const char* key, Eigen::Vector2d& out) const;  // [x, y]
  void readDegrees(const char* key, double& radians) const;  // a value in degrees, stored in radians

  YamlMap child(const char* key) const;              // a sub-map (empty when absent)
  std::vector<YamlMap> maps(const char* key) const;  // a list of maps
  std::vector<Eigen::Vector2d> points(const char* key) const;  // a list of [x, y]

  std::string path(const char* key) const;
  const std::string& file() const { return *file_; }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key_path, const std::string& why) const;
  [[noreturn]] void fail(const char* key, const std::string& why) const;

 private:
  template <typename T>
  T scalar(const char* key, const char* expected) const;
  YAML::Node get(const char* key) const;

  void mark(const char* key) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
  std::shared_ptr<Marks> marks_;
};

// The location of the longest recorded prefix of `key_path` ("" when none).
std::string locate(const YamlMap::Marks& marks, const std::string& key_path);

// Parses a duration with its unit ("100 ms"); false when it is not one.
bool parseDuration(const std::string& text, SimTime& out);

}  // namespace hil::bench
